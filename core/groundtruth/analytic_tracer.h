#pragma once
// Exact ground truth in double for procedural objects, against the surfaces they tessellate
// (scene/analytic_primitive.h): spheres in closed form, tori as a quartic (Eigen's polynomial
// solver, polished by Newton), boxes by slabs.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "math/ray.h"
#include "scene/analytic_primitive.h"

namespace occam {

struct AnalyticHit {
  double t;
  glm::dvec3 normal;  // unit, world space, facing outward
};

// The nearest hit of `ray` with t in (ray.t_min, ray.t_max), or none.
std::optional<AnalyticHit> intersect(const AnalyticPrimitive& shape, const Ray& ray);

// The implicit function of the shape at a world point: < 0 inside, 0 on the surface, > 0 outside
// (a signed distance for the sphere and the box, the torus's own distance to its tube).
double implicit_value(const AnalyticPrimitive& shape, const glm::dvec3& world);

// An object made of primitives: the nearest hit over all of them (Hit::triangle = primitive).
Hit trace_analytic(const std::vector<AnalyticPrimitive>& shapes, const Ray& ray);

}  // namespace occam
