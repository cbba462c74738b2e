#pragma once
// Which stage reads each key of a descriptor, and when a point's settings let it change anything:
// one row per schema key or section, and one for camera keys. A point keeps exactly the keys some
// stage of it reads (its id hashes them), and each stage's key hashes the parameters it reads
// (experiment/plan/stage_keys.h), so a key's row is the one place that says where it matters.
#include <string>
#include <string_view>
#include <vector>

#include "experiment/plan/stage_table.h"

namespace occam {

struct Point;

// What a key's rule may ask of the point: its settings (every key read) and its frame count.
struct KeyContext {
  const PointSettings& settings;
  size_t frames = 1;
};

// A stage that reads a key, where `when` holds (null: wherever the point has the key).
struct KeyUse {
  StageId stage;
  bool (*when)(const KeyContext&, const std::string& key) = nullptr;
  // Read through the point's frames (the eyes of its path, the poses of its motion, the frames
  // it captures at): the stage's key hashes the frame's values, not the key.
  bool through_frames = false;
};

struct KeyRule {
  std::string_view key;      // a key, a section ("scene.eye_path", "shape"), or kCameraKeys
  std::vector<KeyUse> uses;  // none: no stage reads it (the experiment's name)
  // False: read, but no number depends on it, so neither the point's id nor a stage's key does.
  bool changes_numbers = true;
};

// The row of every "<camera>.<key>".
inline constexpr std::string_view kCameraKeys = "<camera>";

const std::vector<KeyRule>& key_rules();
// The key's own row, else its section's, else the camera keys' (the key is a checked one).
const KeyRule& key_rule(const std::string& key);
// Whether some stage of the point reads `key`: the point keeps it.
bool key_applies(const std::string& key, const KeyContext& c);
// Whether `stage` reads `key` as a parameter its key hashes.
bool stage_reads(StageId stage, const std::string& key, const KeyContext& c);
// Whether `key` ("scene.eta", not "param.scene.eta") names the scene a point answers: its scene.*
// and shape.* keys, less those only the refraction reads (which choose how glass is answered:
// the exit, its face maps and bounces) and those no number depends on. Points that differ only
// in those answer the same rays of the same scene, so they share a Pareto front, a plot panel and
// the report's camera verdict.
bool is_scene_key(std::string_view key);
// The schema's scene.* keys that are not: columns.json's "not_scene_keys", which the plots read.
std::vector<std::string> not_scene_keys();
// The point's parameters that change a number, as canonical JSON: what its id hashes.
std::string id_parameters(const Point& p);
// The parameters of `p` that `stage` reads, as canonical JSON.
std::string stage_parameters(const Point& p, StageId stage, size_t frames);

}  // namespace occam
