#pragma once
// How far a camera's float32 arithmetic is from its float64 arithmetic on one set of world
// points: the pixel, depth and unprojected position of each, and its ray speed. The precision
// table (docs/precision.md) and the tests that state float32 bounds both measure through this.
#include <cstddef>
#include <string>
#include <vector>

#include "cameras/camera.h"
#include "math/vector.h"

namespace occam {

// A world point with a direction to measure the ray speed along, and a second direction across
// it whose speed sets the scale: a ray grazing along the line of sight barely moves in the image,
// and its speed's error matters as a share of a typical step, not of its own tiny one.
struct PrecisionSample {
  glm::dvec3 world;
  glm::dvec3 direction;
  glm::dvec3 across;
};

// The worst of one error over the samples, and where it happened (the double image point).
struct WorstError {
  double value = 0;
  glm::dvec2 pixel{0};
  double depth = 0;

  void offer(double v, const glm::dvec2& at_pixel, double at_depth) {
    if (v > value) *this = {v, at_pixel, at_depth};
  }
};

struct FloatPrecision {
  size_t samples = 0;
  size_t measured = 0;  // both precisions project the point
  // Projected by one precision and not the other: rounding across a domain edge (near, far, a
  // hole's rim, a piece's plane).
  size_t domain_disagreements = 0;
  size_t non_finite = 0;  // NaN or Inf out of either precision: must stay 0
  WorstError pixel;       // |pixel_f - pixel_d|, pixels
  WorstError depth;       // |depth_f - depth_d| / depth_d
  // |unproject_f(pixel_d, depth_d) - world| / |world - camera position|: relative, so it reads
  // the same at every scale and distance.
  WorstError position;
  WorstError speed;  // |speed_f - speed_d| / max(speed_d, speed across): ray_speed's error
  double pixel_p99 = 0;
};

// One measured point's errors, as FloatPrecision defines them; position < 0 where float could
// not unproject the double image point.
struct PointError {
  double pixel = 0, depth = 0, position = -1;
};

// `camera_position` is where relative position errors are measured from. With `points`, each
// measured point's errors are appended to it too (the sampled sweep's quantiles).
FloatPrecision measure_float_precision(const Camera<double>& cam_d, const Camera<float>& cam_f,
                                       const std::vector<PrecisionSample>& samples,
                                       const glm::dvec3& camera_position,
                                       std::vector<PointError>* points = nullptr);

}  // namespace occam
