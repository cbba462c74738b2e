#pragma once
// What a ray the truth hits scores in the all-rays errors (docs/metrics.md, "Errors over every
// truth hit") when the method misses it; a hit's error is capped at the same penalty, so a miss
// is never better than a hit. Hit-only errors would reward answering few rays: this counts them.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace occam {

// Position and t: one bounding radius, as far as a hit on the object can lie from another one's
// centre; errors are in bounding radii, so the penalty is the number itself.
inline constexpr double kMissPositionPenaltyRadii = 1.0;
inline constexpr double kMissTPenaltyRadii = 1.0;
// Angle: the angle `kMissAnglePenaltyRadii` bounding radii at the truth point subtend from the
// ray's origin, atan(r / |x_gt - o|).
inline constexpr double kMissAnglePenaltyRadii = 1.0;
// Normal: the largest normal error, since either sign of the normal counts as right.
inline constexpr double kMissNormalPenaltyDeg = 90.0;
// Pixel: `kMissPixelPenaltyRadii` bounding radii in reference pixels, r / texel footprint.
inline constexpr double kMissPixelPenaltyRadii = 1.0;

// Degrees; `truth_distance` is |x_gt - o|, 0 giving 90 degrees.
inline double miss_angle_penalty_deg(double bounding_radius, double truth_distance) {
  return std::atan2(kMissAnglePenaltyRadii * bounding_radius, truth_distance) * 180.0 /
         std::numbers::pi;
}

// Reference pixels; none where the reference has no texel footprint to measure a radius by.
inline std::optional<double> miss_pixel_penalty(double bounding_radius, double texel_footprint) {
  if (!(texel_footprint > 0)) return std::nullopt;
  return kMissPixelPenaltyRadii * bounding_radius / texel_footprint;
}

}  // namespace occam
