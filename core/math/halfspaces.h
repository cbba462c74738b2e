#pragma once
// Convex regions given as intersections of half-spaces {x : dot(n, x) + w >= 0}, each plane a
// vec4 (n, w). Small and exact enough for validating camera geometry, not for large polytopes.
#include <optional>
#include <span>

#include <glm/glm.hpp>

namespace occam {

// A point strictly inside both regions (every plane at least `margin` away), if the two share
// volume; empty when they are disjoint or only touch. Enumerates the vertices of the combined
// region, so keep the plane count small (tens). `scale` sets the tolerance of vertex tests.
std::optional<glm::dvec3> common_interior_point(std::span<const glm::dvec4> a,
                                                std::span<const glm::dvec4> b, double scale,
                                                double margin);

}  // namespace occam
