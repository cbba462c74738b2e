#include "metrics/eye_angle_curve.h"

#include <algorithm>
#include <cmath>

namespace occam {

std::optional<double> first_drop_angle(std::vector<CurveSample> curve, double drop) {
  curve.erase(std::remove_if(curve.begin(), curve.end(),
                             [](const CurveSample& s) {
                               return !std::isfinite(s.angle_deg) || !std::isfinite(s.value);
                             }),
              curve.end());
  if (curve.size() < 2) return std::nullopt;
  std::stable_sort(curve.begin(), curve.end(), [](const CurveSample& a, const CurveSample& b) {
    return a.angle_deg < b.angle_deg;
  });
  const double limit = curve.front().value - drop;
  for (size_t i = 1; i < curve.size(); ++i) {
    if (!(curve[i].value < limit)) continue;
    const CurveSample& a = curve[i - 1];
    const CurveSample& b = curve[i];
    // a is at or above the limit (the first sample below it is b): the crossing lies between.
    const double t = a.value == b.value ? 1.0 : (a.value - limit) / (a.value - b.value);
    return a.angle_deg + std::clamp(t, 0.0, 1.0) * (b.angle_deg - a.angle_deg);
  }
  return std::nullopt;
}

}  // namespace occam
