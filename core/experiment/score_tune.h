#pragma once
// `occam score CAMERA --tune`: a small search over the camera's declared parameters before it is
// scored. One pass of coordinate search: each numeric parameter with a non-zero default that
// placement does not fit (not the view frame, image size, depth range or what fit_to_object
// sets) and that --set does not fix tries half and twice its value, within its range; a value
// is kept when it raises the camera's mean coverage over the suite's scenes. The search runs at
// impostor resolution 256 and the first of the suite's methods the camera runs, on coverage
// alone (timing noise cannot pick a value), into the score's cache.
#include <string>
#include <vector>

#include "experiment/score.h"

namespace occam {

// The chosen values as key=value ("spoc.displacement=0.5"); empty when nothing beat the
// defaults.
std::vector<std::string> tune_camera(const Suite& suite, const ScoreOptions& options);

// The parameters tune_camera searches, for a camera registered as `camera`.
std::vector<std::string> tunable_parameters(const std::string& camera,
                                            const std::vector<std::string>& sets);

}  // namespace occam
