#pragma once
// The stages of an experiment point, declared once: each with its names, the stages whose outputs
// it reads, the frame key by which frames and points share one run of it and the function that
// makes that key, and the times a finished point records of it. Keying a plan's frames, counting
// its runs, the dry run's description and estimates, plan.json's keys, the manifest's record of
// the runs and the shards' description loop over this table, so a new stage is a row here, its
// key, and the builder that runs it with its cache (docs/adding-a-stage.md).
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "experiment/plan/frame.h"
#include "experiment/spec/point_settings.h"

namespace occam {

struct Point;

struct StageDef {
  StageId id;
  std::string_view name;          // as --dry-run prints it: "scene load"
  std::string_view record_name;   // as the manifest's stage_runs records it: "scene"
  std::vector<StageId> upstream;  // the stages whose outputs it reads
  // Its key for frame f of a point (experiment/plan/stage_keys.h), set by the plan in the table's
  // order into the frame's keys: frames and points with one key share the run, and a frame whose
  // key is empty does not run it. Null: it runs once per frame, keyed by none (the intersection).
  std::string (*make_key)(const Point&, const std::vector<Frame>&, size_t f) = nullptr;
  // The key's name in plan.json's frames ("truth_key").
  std::string_view key_name;
  // Whether a point with these settings runs it at all (null: wherever its frame has the key).
  bool (*runs_for)(const PointSettings&) = nullptr;
  // Where a finished point's metrics.json records the time of its first frame's run: the object
  // and the fields summed (per frame, in "frames", where a point has several). Empty: nowhere.
  std::string_view timed_in;
  std::vector<std::string_view> timed_by;
};

// Every stage, each after the stages it reads.
const std::array<StageDef, kStageCount>& stage_table();
const StageDef& stage_def(StageId id);

// The key under which frame `f` of a point with settings `s` runs `stage`: empty where it does
// not, and for the intersection (run by every frame, keyed by no stage key) the empty string too.
const std::string& stage_key(const StageDef& stage, const PointSettings& s, const Frame& f);

// How many runs of each stage.
class StageCounts {
 public:
  size_t& operator[](StageId id) { return runs_[size_t(id)]; }
  size_t operator[](StageId id) const { return runs_[size_t(id)]; }
  StageCounts& operator+=(const StageCounts& other) {
    for (size_t i = 0; i < kStageCount; ++i) runs_[i] += other.runs_[i];
    return *this;
  }
  bool operator==(const StageCounts&) const = default;

 private:
  std::array<size_t, kStageCount> runs_{};
};

}  // namespace occam
