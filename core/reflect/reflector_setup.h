#pragma once
// Building a reflector from its descriptor values, and where an eye should look to see the
// object in it. Shared by `occam compare` and the experiment runner.
#include <string_view>

#include "scene/scene.h"

namespace occam {

// "sphere", "plane" (a square of half side `radius` facing the origin) or "torus" (a mesh).
Reflector make_reflector(std::string_view shape, const glm::dvec3& center, double radius);

// The specular point: the reflector point whose normal bisects the directions to the eye and to
// `object_centre`, found by fixed-point iteration. A plane's centre for planes.
glm::dvec3 specular_point(const Reflector& reflector, const glm::dvec3& eye,
                          const glm::dvec3& object_centre);

}  // namespace occam
