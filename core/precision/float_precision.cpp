#include "precision/float_precision.h"

#include <algorithm>
#include <cmath>

namespace occam {
namespace {

bool finite(double v) {
  return std::isfinite(v);
}
bool finite(const glm::dvec2& v) {
  return finite(v.x) && finite(v.y);
}
bool finite(const glm::dvec3& v) {
  return finite(v.x) && finite(v.y) && finite(v.z);
}

}  // namespace

FloatPrecision measure_float_precision(const Camera<double>& cam_d, const Camera<float>& cam_f,
                                       const std::vector<PrecisionSample>& samples,
                                       const glm::dvec3& camera_position,
                                       std::vector<PointError>* points) {
  FloatPrecision r;
  std::vector<double> pixel_errors;
  for (const PrecisionSample& s : samples) {
    ++r.samples;
    const auto d = cam_d.project(s.world);
    const auto f = cam_f.project(glm::vec3(s.world));
    if (d && !(finite(d->pixel) && finite(d->depth))) ++r.non_finite;
    if (f && !(finite(glm::dvec2(f->pixel)) && finite(double(f->depth)))) ++r.non_finite;
    if (bool(d) != bool(f)) ++r.domain_disagreements;
    if (!d || !f) continue;
    ++r.measured;
    const double pixel_error = glm::length(glm::dvec2(f->pixel) - d->pixel);
    pixel_errors.push_back(pixel_error);
    r.pixel.offer(pixel_error, d->pixel, d->depth);
    PointError point{pixel_error, std::abs(double(f->depth) - d->depth) / d->depth};
    r.depth.offer(point.depth, d->pixel, d->depth);

    if (const auto back = cam_f.unproject(glm::vec2(d->pixel), float(d->depth))) {
      const glm::dvec3 x(*back);
      if (!finite(x)) ++r.non_finite;
      const double distance = std::max(glm::length(s.world - camera_position), 1e-300);
      point.position = glm::length(x - s.world) / distance;
      r.position.offer(point.position, d->pixel, d->depth);
    }
    if (points) points->push_back(point);
    const auto speed_d = cam_d.ray_speed(s.world, s.direction);
    const auto speed_f = cam_f.ray_speed(glm::vec3(s.world), glm::vec3(s.direction));
    if (speed_f && !finite(double(*speed_f))) ++r.non_finite;
    const double scale =
        std::max(speed_d.value_or(0.0), cam_d.ray_speed(s.world, s.across).value_or(0.0));
    if (speed_d && speed_f && scale > 0)
      r.speed.offer(std::abs(double(*speed_f) - *speed_d) / scale, d->pixel, d->depth);
  }
  if (!pixel_errors.empty()) {
    const size_t k = std::min(pixel_errors.size() - 1, pixel_errors.size() * 99 / 100);
    std::nth_element(pixel_errors.begin(), pixel_errors.begin() + std::ptrdiff_t(k),
                     pixel_errors.end());
    r.pixel_p99 = pixel_errors[k];
  }
  return r;
}

}  // namespace occam
