#pragma once
// A glass sphere for the refraction tests: the analytic primitive, and the exit of a ray through
// it in closed form.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/analytic_primitive.h"

namespace occam::testing {

inline constexpr double kPi = std::numbers::pi;

inline AnalyticPrimitive sphere_at(const glm::dvec3& centre, double radius) {
  AnalyticPrimitive s;
  s.kind = AnalyticPrimitive::Kind::kSphere;
  s.size = glm::dvec3(radius);
  s.to_world = glm::translate(glm::dmat4(1.0), centre);
  return s;
}

// A ray through a sphere in closed form, by the angles in its plane of incidence: it enters at
// angle i to the normal, refracts to angle r, crosses the chord that subtends pi - 2r at the
// centre and leaves at angle i again.
struct SphereExit {
  glm::dvec3 point, direction;
};
inline SphereExit closed_form_exit(const glm::dvec3& centre, double radius, double index,
                                   const glm::dvec3& entry, const glm::dvec3& d) {
  const glm::dvec3 n1 = (entry - centre) / radius;
  const double cos_i = -glm::dot(d, n1);
  const double i = std::acos(std::clamp(cos_i, -1.0, 1.0));
  const double r = std::asin(std::sin(i) / index);
  const glm::dvec3 across = d + cos_i * n1;  // the tangent the ray moves along
  const glm::dvec3 e2 = glm::length(across) > 0 ? glm::normalize(across) : glm::dvec3(0.0);
  const double phi = kPi - 2.0 * r;
  const glm::dvec3 n2 = std::cos(phi) * n1 + std::sin(phi) * e2;
  const glm::dvec3 t2 = -std::sin(phi) * n1 + std::cos(phi) * e2;
  return {centre + radius * n2, std::cos(i) * n2 + std::sin(i) * t2};
}

}  // namespace occam::testing
