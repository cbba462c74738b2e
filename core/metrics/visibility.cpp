#include "metrics/visibility.h"

#include <cmath>

namespace occam {

std::vector<double> first_surface_from(const EmbreeTracer& tracer, const glm::dvec3& centre,
                                       std::span<const glm::dvec3> points) {
  std::vector<Ray> rays(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const glm::dvec3 d = points[i] - centre;
    const double length = glm::length(d);
    rays[i].origin = centre;
    rays[i].direction = length > 0 ? d / length : glm::dvec3(0, 0, 1);
  }
  std::vector<Hit> hits(rays.size());
  tracer.trace(rays, hits);
  std::vector<double> t(points.size());
  for (size_t i = 0; i < t.size(); ++i) t[i] = hits[i].t;  // infinity where nothing is hit
  return t;
}

bool blocked(double first_surface, double distance, double eps) {
  return first_surface < distance - eps;
}

Visibility visibility_from(const EmbreeTracer& tracer, const glm::dvec3& centre,
                           std::span<const glm::dvec3> points, double eps) {
  Visibility v{first_surface_from(tracer, centre, points), std::vector<uint8_t>(points.size(), 0)};
  for (size_t i = 0; i < points.size(); ++i) {
    const double distance = glm::distance(points[i], centre);
    if (!std::isfinite(v.first_surface[i])) v.first_surface[i] = distance;
    v.hidden[i] = blocked(v.first_surface[i], distance, eps);
  }
  return v;
}

}  // namespace occam
