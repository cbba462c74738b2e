#include "reflect/reflector_setup.h"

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

glm::dvec3 specular_point(const Reflector& r, const glm::dvec3& eye,
                          const glm::dvec3& object_centre) {
  const double radius = r.shape == ReflectorShape::kPlane ? 0.0 : r.radius;
  glm::dvec3 p = r.center - radius * glm::normalize(r.center - object_centre);
  for (int i = 0; i < 20 && radius > 0; ++i)
    p = r.center +
        radius * glm::normalize(glm::normalize(eye - p) + glm::normalize(object_centre - p));
  return p;
}

}  // namespace occam
