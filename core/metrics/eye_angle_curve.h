#pragma once
// Error against eye angle: how one point's measure changes as the eye leaves the eye its impostor
// was placed for (experiment/plan/eye_path.h), frame by frame, on one capture.
#include <optional>
#include <vector>

namespace occam {

struct CurveSample {
  double angle_deg = 0;
  double value = 0;
};

// The angle at which `curve` (in any order; sorted here by angle) first lies more than `drop`
// below its value at the smallest angle, linearly interpolated between the samples on either
// side of the crossing; nullopt when it never does, or with fewer than two samples.
std::optional<double> first_drop_angle(std::vector<CurveSample> curve, double drop);

}  // namespace occam
