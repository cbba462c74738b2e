#include "reflect/reflector_setup.h"

#include <cmath>

#include "scene/procedural.h"

namespace occam {

Reflector make_reflector(std::string_view shape, const glm::dvec3& center, double radius) {
  Reflector r;
  r.center = center;
  r.radius = radius;
  if (shape == "plane") {
    r.shape = ReflectorShape::kPlane;
    r.normal = glm::normalize(-center);
  } else if (shape == "torus") {
    r.shape = ReflectorShape::kMesh;
    r.mesh = make_torus(radius, 0.35 * radius, 96, 32);
    r.mesh.transform(make_transform(center, {1, 0, 0}, 60.0, 1.0));
  }
  return r;
}

glm::dvec3 default_eye(std::string_view shape) {
  // The plane faces the object, so an eye beside it sees part of the object's mirror image; the
  // torus's tube passes close to the object, its reflection a strip seen best from above.
  if (shape == "plane") return {1.0, 0.5, 1.2};
  if (shape == "torus") return {-0.5, 1.2, 2.5};
  return {0.8, 1.5, 2.0};
}

glm::dvec3 specular_point(const Reflector& r, const glm::dvec3& eye,
                          const glm::dvec3& object_centre) {
  if (r.shape == ReflectorShape::kPlane) {
    // Where the line from the eye to the object's mirror image crosses the plane; with the eye
    // and the object on opposite sides there is none, and the centre is as good as any point.
    const glm::dvec3 n = glm::normalize(r.normal);
    const glm::dvec3 image = object_centre - 2.0 * glm::dot(object_centre - r.center, n) * n;
    const double denom = glm::dot(image - eye, n);
    if (glm::dot(eye - r.center, n) * glm::dot(object_centre - r.center, n) <= 0 ||
        std::abs(denom) < 1e-12)
      return r.center;
    return eye + (glm::dot(r.center - eye, n) / denom) * (image - eye);
  }
  if (r.shape == ReflectorShape::kMesh) {
    // The face centre whose normal best bisects the directions to the eye and the object, among
    // faces turned toward both (occlusion by the reflector itself is ignored).
    glm::dvec3 best = r.center;
    double best_cos = -2.0;
    for (const glm::uvec3& tri : r.mesh.triangles) {
      const glm::dvec3 a(r.mesh.positions[tri.x]), b(r.mesh.positions[tri.y]),
          c(r.mesh.positions[tri.z]);
      const glm::dvec3 centre = (a + b + c) / 3.0, cross = glm::cross(b - a, c - a);
      if (glm::length(cross) == 0.0) continue;
      glm::dvec3 n = glm::normalize(cross);
      const glm::dvec3 to_eye = glm::normalize(eye - centre),
                       to_object = glm::normalize(object_centre - centre);
      if (glm::dot(n, to_eye) < 0) n = -n;
      if (glm::dot(n, to_object) <= 0) continue;
      const double cos = glm::dot(n, glm::normalize(to_eye + to_object));
      if (cos > best_cos) {
        best_cos = cos;
        best = centre;
      }
    }
    return best;
  }
  const double radius = r.radius;
  glm::dvec3 p = r.center - radius * glm::normalize(r.center - object_centre);
  for (int i = 0; i < 20; ++i)
    p = r.center +
        radius * glm::normalize(glm::normalize(eye - p) + glm::normalize(object_centre - p));
  return p;
}

}  // namespace occam
