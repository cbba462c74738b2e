#pragma once
// One frame of an experiment point: where the eye is and where the object is (a frame index is
// time), with the keys of the stages that frame needs. A point without an eye path or motion has
// one frame; with them, its frames share whatever their keys share (experiment/plan/plan.h).
#include <array>
#include <cstddef>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "scene/wobble.h"

namespace occam {

// The stages of an experiment point (experiment/plan/stage_table.h has their rows), each after the
// stages it reads.
enum class StageId {
  kScene,
  kRefraction,
  kGroundTruth,
  kReference,
  kCapture,
  kEnvmapCapture,
  kEyeBuffer,
  kIntersection,
};
inline constexpr size_t kStageCount = 8;

struct Frame {
  glm::dvec3 eye{0.0};
  // At the impostor centre (the reflector centre), between this eye and scene.eye, the eye the
  // impostor was placed for; and this eye's distance from it over scene.eye's.
  double angle_deg = 0, distance_ratio = 1;
  glm::dmat4 pose{1.0};  // the object's rigid motion at this frame ([scene.motion])
  // kind = "wobble": the ripple and the frame it is at (0: the mesh as loaded).
  Wobble wobble{};
  size_t wobble_frame = 0;
  // The frame whose capture answers this one ([impostor] capture_policy): this frame or an
  // earlier one, whose pose the impostor shows.
  size_t capture_frame = 0;
  // capture_policy = "on_error": the object's motion in the impostor of the last capture before
  // this frame, texels (experiment/plan/capture_estimate.h); empty where it could not be estimated.
  std::optional<double> capture_motion_texels;
  // Its key of each stage (set by the plan, experiment/plan/stage_keys.h): the object at this
  // pose, its rays (with their truth where it is traced), their truth, its reference, the
  // capture (or cube map) of capture_frame's pose, and the eye's own buffer (ssr). Empty: the frame
  // does not run the stage.
  std::array<std::string, kStageCount> keys;
  const std::string& key(StageId stage) const { return keys[size_t(stage)]; }
  std::string& key(StageId stage) { return keys[size_t(stage)]; }
};

}  // namespace occam
