#pragma once
// Each stage's key for frame `f` of a point (experiment/plan/stage_table.h): the hash of the keys
// of the stages it reads and of the parameters it reads, so points and frames with one key can
// share one run. Empty: the frame does not run the stage. Called in the table's order, so a key
// may read the keys of earlier stages, of any frame.
#include <string>
#include <vector>

namespace occam {

struct Point;
struct Frame;

// The object at the frame's pose and wobble (the point's scene where it has neither).
std::string scene_key_of(const Point& p, const std::vector<Frame>& frames, size_t f);
// The frame's rays and their exact hits (analytic or Embree), at its eye; none without truth.
std::string truth_key_of(const Point& p, const std::vector<Frame>& frames, size_t f);
// The scene's reference at its own resolution (and band keys).
std::string reference_key_of(const Point& p, const std::vector<Frame>& frames, size_t f);
// The impostor of the scene at the frame's capture frame: the [impostor] and camera keys.
std::string capture_key_of(const Point& p, const std::vector<Frame>& frames, size_t f);
// envmap's cube map of that scene at the impostor resolution.
std::string envmap_key_of(const Point& p, const std::vector<Frame>& frames, size_t f);

}  // namespace occam
