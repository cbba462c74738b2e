#pragma once
// `occam score CAMERA --tune`: a small search over the camera's declared parameters before it is
// scored. One pass of coordinate search over each numeric parameter that placement does not fit
// (not the view frame, image size, depth range or what fit_to_object sets; the placement keys
// it reads, such as the pinhole's distance_scale and fov_margin, are searched), that --set does
// not fix, and whose default is neither 0 nor an end of its range (those are switches: fx = 0
// takes the field of view, cx = -1 the image centre). Every camera gets the same budget,
// kTuneSettings settings, dealt over its parameters in pairs, one a turn (a camera with more
// than four parameters gets one pair each, more in all): a parameter with h pairs tries its
// declared default times 2^(k/h) for k = -h..-1, 1..h (half and twice each for the SPOC's four
// parameters; also 2^(+-1/2) for the pinhole's two), within the range (for a built-in camera
// the start is that default, not a suite descriptor's value), and keeps a value that raises the
// camera's mean coverage over the suite's scenes. The search runs at impostor resolution 256
// and the first of the suite's methods the camera runs (unless --set gives them), on coverage
// alone (timing noise cannot pick a value), untimed, into the score's cache: the score's timed
// run computes those points again.
#include <cstddef>
#include <string>
#include <vector>

#include "experiment/score/score.h"

namespace occam {

// Settings a tuning tries besides the defaults, for every camera with one to four parameters
// to tune.
inline constexpr size_t kTuneSettings = 8;

// One parameter's values to try, in the order tried.
struct TuneStep {
  std::string name;
  std::vector<double> values;
};

// The parameters tune_camera searches, for a camera registered as `camera`.
std::vector<std::string> tunable_parameters(const std::string& camera,
                                            const std::vector<std::string>& sets);
// Each of them with the values tried.
std::vector<TuneStep> tuning_steps(const std::string& camera, const std::vector<std::string>& sets);

// What the search found: the chosen values as key=value ("spoc.displacement=0.5"; empty when
// nothing beat the defaults), and every setting tried, the defaults first.
ScoreTuning tune_camera(const Suite& suite, const ScoreOptions& options);

}  // namespace occam
