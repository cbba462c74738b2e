#include "experiment/plan/stage_table.h"

#include "experiment/plan/stage_keys.h"

namespace occam {

namespace {

bool refracts(const PointSettings& s) {
  return s.scene.refracts();
}

}  // namespace

const std::array<StageDef, kStageCount>& stage_table() {
  using enum StageId;
  static const std::array<StageDef, kStageCount> table = {{
      {kScene, "scene load", "scene", {}, &Frame::scene_key, "scene_key", &scene_key_of},
      // Refracted rays are traced through the glass with the truth, under its key.
      {kRefraction,
       "refraction",
       "refraction",
       {kScene},
       &Frame::truth_key,
       "truth_key",
       nullptr,
       &refracts,
       "refraction",
       {"exact_ms", "exit_method_ms", "exit_capture_ms"}},
      // The exact hits of the frame's rays (refracted: the exits the refraction traced).
      {kGroundTruth,
       "ground truth",
       "ground_truth",
       {kScene, kRefraction},
       &Frame::truth_key,
       "truth_key",
       &truth_key_of},
      {kReference,
       "reference",
       "reference",
       {kScene, kGroundTruth},
       &Frame::reference_key,
       "reference_key",
       &reference_key_of},
      {kCapture,
       "capture",
       "capture",
       {kScene},
       &Frame::capture_key,
       "capture_key",
       &capture_key_of,
       nullptr,
       "capture",
       {"capture_wall_ms", "exact_ms"}},
      {kEnvmapCapture,
       "envmap capture",
       "envmap_capture",
       {kScene},
       &Frame::envmap_key,
       "envmap_key",
       &envmap_key_of},
      {kIntersection,
       "intersection",
       "intersection",
       {kGroundTruth, kCapture, kEnvmapCapture},
       nullptr,
       "",
       nullptr,
       nullptr,
       "metrics",
       {"intersection_wall_ms"}},
  }};
  return table;
}

const StageDef& stage_def(StageId id) {
  return stage_table()[size_t(id)];
}

const std::string& stage_key(const StageDef& stage, const PointSettings& s, const Frame& f) {
  static const std::string none;
  if (!stage.key || (stage.runs_for && !stage.runs_for(s))) return none;
  return f.*stage.key;
}

}  // namespace occam
