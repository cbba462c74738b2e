#pragma once
// Motion of the object over a point's frames ([scene.motion]). Rigid: frame i of n turns the
// object by i/(n-1) of `rotate_deg` about `axis` through its centre and moves it by i/(n-1) of
// `translate`. Wobble: its surface ripples along its normals (scene/wobble.h), by `amplitude`,
// `wavenumber` and `rate`. Time is the frame index. Each frame's ground truth is traced on the
// moved object (a rebuilt Embree BVH), and the impostor shows the pose of the frame it was captured
// at
// ([impostor] capture_policy).
#include <map>
#include <set>
#include <string>
#include <vector>

#include "experiment/spec/frame_sections.h"
#include "experiment/spec/point_settings.h"
#include "params/param.h"
#include "scene/wobble.h"

namespace occam {

// Whether [scene.motion] key `key` (full name) is read by motion `kind`.
bool motion_key_applies(const std::string& key, const std::string& kind);

// The object's pose at each frame (one identity pose without motion, identity poses for a
// wobble); `given` holds the keys the descriptor or --set gave, so a motion key its kind does not
// read is an error at its place.
std::vector<glm::dmat4> motion_poses(const std::map<std::string, LocatedValue>& located,
                                     const MotionSettings& motion,
                                     const std::set<std::string>& given);

// The ripple of kind = "wobble" (amplitude 0 for other kinds).
Wobble motion_wobble(const MotionSettings& motion);

// The frame whose capture answers frame `f` under the point's capture policy: 0 (once), f
// (every_frame), or the last multiple of k (every_k). on_error starts at 0 and is set by the plan
// from its estimate (experiment/plan/capture_estimate.h).
size_t capture_frame_of(size_t f, CapturePolicy policy, size_t every_k);

}  // namespace occam
