#pragma once
// Rigid motion of the object over a point's frames ([scene.motion]): frame i of n turns the object
// by i/(n-1) of `rotate_deg` about `axis` through its centre and moves it by i/(n-1) of
// `translate`. Time is the frame index. Each frame's ground truth is traced on the moved object
// (a rebuilt Embree BVH), and the impostor shows the pose of the frame it was captured at
// ([impostor] capture_policy).
#include <map>
#include <set>
#include <string>
#include <vector>

#include "params/param.h"

namespace occam {

inline constexpr const char* kMotionPrefix = "scene.motion.";

// The object's pose at each frame (one identity pose without motion); `given` holds the keys
// the descriptor or --set gave, so a motion key without kind = "rigid" is an error at its place.
std::vector<glm::dmat4> motion_poses(const std::map<std::string, LocatedValue>& located,
                                     const std::set<std::string>& given);

// The frame whose capture answers frame `f` under the point's capture policy: 0 (once), f
// (every_frame), or the last multiple of k (every_k).
size_t capture_frame_of(size_t f, const std::string& policy, size_t every_k);

}  // namespace occam
