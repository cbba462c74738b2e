#pragma once
// An indexed triangle mesh in world space: the one geometry type every stage shares (raster
// capture, Embree ground truth, the float64 brute-force check).
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "math/bounds.h"

namespace occam {

struct TriangleMesh {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;

  size_t triangle_count() const { return triangles.size(); }
  Bounds3 bounds() const;
  // Ritter-style sphere: not minimal, but tight within a few percent and O(n).
  BoundingSphere bounding_sphere() const;
  // Unit face normal from the winding order (zero for degenerate triangles).
  glm::vec3 face_normal(size_t triangle) const;
  std::vector<glm::vec4> face_normals() const;  // xyz normal, w unused: the std430 layout

  void transform(const glm::dmat4& matrix);
  // Scales and moves the mesh so its bounding sphere is the unit sphere at the origin.
  void normalize_to_unit_sphere();
  // Throws occam::Error when an index is out of range or a position is not finite.
  void validate() const;
};

// Concatenates meshes; triangle ids of later meshes are offset by earlier triangle counts.
TriangleMesh merge(const std::vector<TriangleMesh>& meshes);

}  // namespace occam
