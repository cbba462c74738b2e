#pragma once
// Building a reflector from its descriptor values, and where an eye should look to see the
// object in it. Shared by `occam compare` and the experiment runner.
#include <optional>
#include <string_view>

#include "scene/analytic_primitive.h"
#include "scene/scene.h"
#include "util/error.h"

namespace occam {

// "sphere", "plane" (a square of half side `radius` facing the origin), "torus" (a mesh), or
// any object scene.object takes (a mesh file, assimp:<path>, procedural:<name>), scaled to
// bounding radius `radius` about `center`. A mesh is loaded once per process.
Reflector make_reflector(std::string_view shape, const glm::dvec3& center, double radius,
                         const SourceLocation& where = {"scene.reflector"});

// The closed form of a built-in shape as make_reflector places it: the sphere, or the torus its
// mesh tessellates (96 x 32); none for the plane and for objects.
std::optional<AnalyticPrimitive> smooth_reflector(std::string_view shape, const glm::dvec3& center,
                                                  double radius);

// Fails, located at `where`, for a shape that is neither built in nor an object that exists.
void check_reflector(const std::string& shape, const SourceLocation& where);

// An eye that sees the object (radius 1 at the origin) in the default reflector of each shape
// (centre (2.2, 0, 0), radius 0.8): the scene's eye when the descriptor gives none.
glm::dvec3 default_eye(std::string_view shape);
// For refracted rays, an eye that looks at the object through the default reflector, from
// beyond it (the eye, the glass centre and the object nearly on one line).
glm::dvec3 default_refraction_eye();

// The specular point: the reflector point whose normal bisects the directions to the eye and to
// `object_centre`: for a sphere by bisection on the great circle (throws an Error when there is
// none); for a plane in closed form through the object's mirror image; for a mesh the best face
// centre.
glm::dvec3 specular_point(const Reflector& reflector, const glm::dvec3& eye,
                          const glm::dvec3& object_centre);
glm::dvec3 sphere_specular_point(const glm::dvec3& centre, double radius, const glm::dvec3& eye,
                                 const glm::dvec3& object_centre);

}  // namespace occam
