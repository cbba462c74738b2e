#include "scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>

namespace occam {

Bounds3 Scene::bounds() const {
  Bounds3 b;
  for (const SceneObject& o : objects) b.extend(o.mesh.bounds());
  return b;
}

BoundingSphere Scene::bounding_sphere() const {
  BoundingSphere s;
  const Bounds3 b = bounds();
  if (b.empty()) return s;
  s.center = b.center();
  for (const SceneObject& o : objects)
    for (const glm::vec3& p : o.mesh.positions)
      s.radius = std::max(s.radius, glm::distance(s.center, glm::dvec3(p)));
  return s;
}

size_t Scene::triangle_count() const {
  size_t n = 0;
  for (const SceneObject& o : objects) n += o.mesh.triangle_count();
  return n;
}

TriangleMesh Scene::merged_mesh() const {
  std::vector<TriangleMesh> meshes;
  for (const SceneObject& o : objects) meshes.push_back(o.mesh);
  return merge(meshes);
}

std::vector<uint32_t> Scene::object_of_triangle() const {
  std::vector<uint32_t> ids;
  for (size_t i = 0; i < objects.size(); ++i)
    ids.insert(ids.end(), objects[i].mesh.triangle_count(), uint32_t(i));
  return ids;
}

glm::dmat4 make_transform(const glm::dvec3& translate, const glm::dvec3& axis, double deg,
                          double scale) {
  glm::dmat4 m = glm::translate(glm::dmat4(1.0), translate);
  if (deg != 0.0 && glm::length(axis) > 0.0)
    m = glm::rotate(m, glm::radians(deg), glm::normalize(axis));
  return glm::scale(m, glm::dvec3(scale));
}

}  // namespace occam
