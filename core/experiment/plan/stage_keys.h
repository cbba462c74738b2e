#pragma once
// Each stage's key for frame `f` of a point (experiment/plan/stage_table.h): the hash of the keys
// of the stages it reads and of the parameters it reads, so points and frames with one key can
// share one run. Empty: the frame does not run the stage. Called in the table's order, so a key
// may read the keys of earlier stages, of any frame.
#include <string>
#include <vector>

#include "experiment/plan/stage_table.h"

namespace occam {

struct Point;

// The key of a stage that reads its upstream stages' outputs of the frame and its own parameters
// (experiment/plan/key_rules.h): the hash of those keys and parameters, empty where an upstream
// key is (the frame runs no such input) or the point's settings do not run the stage. A new
// stage's row names `&key_from_upstream<StageId::k...>` unless its key needs more.
std::string key_from_upstream(StageId stage, const Point& p, const std::vector<Frame>& frames,
                              size_t f);
template <StageId S>
std::string key_from_upstream(const Point& p, const std::vector<Frame>& frames, size_t f) {
  return key_from_upstream(S, p, frames, f);
}

// The object at the frame's pose and wobble (the point's scene where it has neither).
std::string scene_key_of(const Point& p, const std::vector<Frame>& frames, size_t f);
// The frame's rays at its eye (refracted: through the glass as its keys say) and, where the point
// traces its truth, their exact hits too: one run holds both.
std::string rays_key_of(const Point& p, const std::vector<Frame>& frames, size_t f);
// The rays' exact hits (analytic or Embree): the rays' key; none without truth.
std::string truth_key_of(const Point& p, const std::vector<Frame>& frames, size_t f);
// The impostor of the scene at the frame's capture frame: the [impostor] and camera keys.
std::string capture_key_of(const Point& p, const std::vector<Frame>& frames, size_t f);
// ssr's buffer: the eye's own view of the frame's scene from the frame's eye.
std::string eye_buffer_key_of(const Point& p, const std::vector<Frame>& frames, size_t f);
// envmap's cube map of that scene at the impostor resolution.
std::string envmap_key_of(const Point& p, const std::vector<Frame>& frames, size_t f);

}  // namespace occam
