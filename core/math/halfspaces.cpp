#include "math/halfspaces.h"

#include <vector>

namespace occam {

std::optional<glm::dvec3> common_interior_point(std::span<const glm::dvec4> a,
                                                std::span<const glm::dvec4> b, double scale,
                                                double margin) {
  std::vector<glm::dvec4> planes(a.begin(), a.end());
  planes.insert(planes.end(), b.begin(), b.end());
  for (glm::dvec4& p : planes) p /= std::max(1e-300, glm::length(glm::dvec3(p)));
  const auto slack = [&](const glm::dvec3& x) {
    double s = 1e300;
    for (const glm::dvec4& p : planes) s = std::min(s, glm::dot(glm::dvec3(p), x) + p.w);
    return s;
  };
  // The region's vertices: every feasible intersection of three planes.
  glm::dvec3 sum(0.0);
  int count = 0;
  const double tolerance = 1e-9 * scale;
  for (size_t i = 0; i < planes.size(); ++i)
    for (size_t j = i + 1; j < planes.size(); ++j)
      for (size_t k = j + 1; k < planes.size(); ++k) {
        const glm::dmat3 m = glm::transpose(
            glm::dmat3(glm::dvec3(planes[i]), glm::dvec3(planes[j]), glm::dvec3(planes[k])));
        if (std::abs(glm::determinant(m)) < 1e-12) continue;
        const glm::dvec3 x = glm::inverse(m) * -glm::dvec3(planes[i].w, planes[j].w, planes[k].w);
        if (slack(x) < -tolerance) continue;
        sum += x;
        ++count;
      }
  if (count < 4) return std::nullopt;
  // The vertices' mean is interior exactly when the region has volume.
  const glm::dvec3 centre = sum / double(count);
  if (slack(centre) <= margin) return std::nullopt;
  return centre;
}

}  // namespace occam
