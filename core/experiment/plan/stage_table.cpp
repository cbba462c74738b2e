#include "experiment/plan/stage_table.h"

#include "experiment/plan/stage_keys.h"

namespace occam {

namespace {

bool refracts(const PointSettings& s) {
  return s.scene.refracts();
}

bool searches_eye_buffer(const PointSettings& s) {
  return s.intersect.method == Method::kSsr;
}

}  // namespace

const std::array<StageDef, kStageCount>& stage_table() {
  using enum StageId;
  static const std::array<StageDef, kStageCount> table = {{
      {kScene, "scene load", "scene", {}, &scene_key_of, "scene_key"},
      // Refracted rays are traced through the glass, in one run with their truth where it is
      // traced.
      {kRefraction,
       "refraction",
       "refraction",
       {kScene},
       &rays_key_of,
       "rays_key",
       &refracts,
       "refraction",
       {"exact_ms", "exit_method_ms", "exit_capture_ms"}},
      // The exact hits of the frame's rays (refracted: the exits the refraction traced).
      {kGroundTruth,
       "ground truth",
       "ground_truth",
       {kScene, kRefraction},
       &truth_key_of,
       "truth_key"},
      {kReference,
       "reference",
       "reference",
       {kScene, kGroundTruth},
       &key_from_upstream<kReference>,
       "reference_key"},
      {kCapture,
       "capture",
       "capture",
       {kScene},
       &capture_key_of,
       "capture_key",
       nullptr,
       "capture",
       {"capture_wall_ms", "exact_ms"}},
      {kEnvmapCapture,
       "envmap capture",
       "envmap_capture",
       {kScene},
       &envmap_key_of,
       "envmap_key",
       nullptr,
       "capture",
       {"capture_wall_ms"}},
      // What the eye itself sees, rasterized at each frame's eye: ssr searches it.
      {kEyeBuffer,
       "eye buffer",
       "eye_buffer",
       {kScene},
       &eye_buffer_key_of,
       "eye_buffer_key",
       &searches_eye_buffer,
       "capture",
       {"capture_wall_ms"}},
      {kIntersection,
       "intersection",
       "intersection",
       {kGroundTruth, kCapture, kEnvmapCapture, kEyeBuffer},
       nullptr,
       "",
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
  if (!stage.make_key || (stage.runs_for && !stage.runs_for(s))) return none;
  return f.key(stage.id);
}

}  // namespace occam
