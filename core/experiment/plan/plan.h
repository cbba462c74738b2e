#pragma once
// The plan: the sweep expanded into points, each with only the stages its outputs need. Points
// are named by a hash of their canonical parameters, never by position, so nothing is renumbered.
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "experiment/plan/eye_path.h"
#include "experiment/plan/stage_table.h"
#include "experiment/spec/descriptor.h"
#include "experiment/spec/point_settings.h"
#include "groundtruth/embree_tracer.h"
#include "math/bounds.h"

namespace occam {

struct Point {
  std::string id;         // 16 hex digits of the canonical parameters' hash
  std::string canonical;  // canonical JSON of params (sorted keys)
  std::map<std::string, ParamValue>
      params;              // schema defaults + base + axis values; camera keys of its camera only
  PointSettings settings;  // the sections' keys of params, typed (read_point_settings)
  // Stage keys: points that share a key share that stage's output. The capture and cube map
  // keys are the first frame's.
  std::string scene_key, capture_key, envmap_key;
  // The parameters each stage reads (experiment/plan/key_rules.h), as canonical JSON: what its
  // key hashes besides its inputs' keys, the same for every frame (set by the plan before the
  // keys).
  std::array<std::string, kStageCount> stage_parameters;
  const std::string& parameters_of(StageId stage) const { return stage_parameters[size_t(stage)]; }
  // Its frames, each with its stage keys: one frame at scene.eye, or the frames of
  // [scene.eye_path] and [scene.motion].
  std::vector<Frame> frames;
  // What planning warned of for this point (a mesh rounded on import, an eye that sees nothing of
  // the object or sits inside it): its metrics.json records them, and the report lists them.
  std::vector<std::string> warnings;
  bool has_eye_path() const { return params.count("scene.eye_path.kind") != 0; }
  bool has_motion() const { return params.count("scene.motion.kind") != 0; }

  const ParamValue& at(const std::string& key) const;
  std::string text(const std::string& key) const { return std::get<std::string>(at(key)); }
  int64_t integer(const std::string& key) const { return std::get<int64_t>(at(key)); }
  double number(const std::string& key) const;
  bool flag(const std::string& key) const { return std::get<bool>(at(key)); }
};

struct Plan {
  std::vector<Point> points;
  StageCounts stages;  // how many times each stage runs for the whole plan
  // Located, each once: settings that run but cannot measure anything or change the numbers.
  // Every point's own (Point::warnings) are among them.
  std::vector<std::string> warnings;
};

// The most points one plan may hold (planning holds every point in memory).
inline constexpr size_t kMaxPlanPoints = 100000;

// An object as planning checks cameras and eyes against it, loaded once per object name.
struct PlannedObject {
  BoundingSphere bounds;
  std::unique_ptr<EmbreeTracer> tracer;
  std::vector<glm::dvec3> vertices;   // up to 4096 of them, to test what a camera sees
  std::vector<glm::dvec3> normals;    // their rest normals (scene/wobble.h)
  std::vector<std::string> warnings;  // what loading it rounded or lost
};
using PlannedObjects = std::map<std::string, PlannedObject>;

struct PlanOptions {
  size_t max_points = kMaxPlanPoints;
  // Objects already loaded, kept by a caller that plans many descriptors (a fuzzer, a test);
  // null: loaded for this plan alone.
  PlannedObjects* objects = nullptr;
};

Plan make_plan(const Descriptor& d, const PlanOptions& options = {});
StageCounts count_stages(const std::vector<Point>& points);   // each stage once per distinct key
std::string describe(const Plan& plan, const Descriptor& d);  // what --dry-run prints

std::string hash_hex(const std::string& text);  // FNV-1a, 64 bit
std::string value_json(const ParamValue& v);    // a ParamValue as JSON text

}  // namespace occam
