#pragma once
// A scene: the objects that get impostors, the reflectors whose rays query them, and the eye.
#include <string>
#include <vector>

#include "scene/triangle_mesh.h"

namespace occam {

struct SceneObject {
  std::string name;
  TriangleMesh mesh;  // world space
  glm::vec3 albedo{0.8f, 0.8f, 0.8f};
};

enum class ReflectorShape { kSphere, kPlane, kMesh };

struct Reflector {
  ReflectorShape shape = ReflectorShape::kSphere;
  glm::dvec3 center{0.0};
  double radius = 1.0;         // sphere
  glm::dvec3 normal{0, 1, 0};  // plane
  TriangleMesh mesh;           // mesh reflectors
};

struct Eye {
  glm::dvec3 position{0, 0, 4};
  glm::dvec3 look_at{0, 0, 0};
  glm::dvec3 up{0, 1, 0};
  double fov_y_deg = 45.0;
};

struct Scene {
  std::vector<SceneObject> objects;
  std::vector<Reflector> reflectors;
  Eye eye;

  Bounds3 bounds() const;
  BoundingSphere bounding_sphere() const;
  size_t triangle_count() const;
  // All object meshes as one; triangle t of the result belongs to object object_of_triangle()[t].
  TriangleMesh merged_mesh() const;
  std::vector<uint32_t> object_of_triangle() const;
};

// Scale, then rotate about an axis, then translate: the order descriptors expect.
glm::dmat4 make_transform(const glm::dvec3& translate, const glm::dvec3& rotate_axis,
                          double rotate_deg, double scale);

}  // namespace occam
