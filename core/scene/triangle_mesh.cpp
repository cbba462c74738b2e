#include "scene/triangle_mesh.h"

#include <cmath>

#include <fmt/format.h>

#include "util/error.h"

namespace occam {

Bounds3 TriangleMesh::bounds() const {
  Bounds3 b;
  for (const glm::vec3& p : positions) b.extend(glm::dvec3(p));
  return b;
}

BoundingSphere TriangleMesh::bounding_sphere() const {
  BoundingSphere s;
  if (positions.empty()) return s;
  // Start from the box centre, then grow to cover stragglers.
  s.center = bounds().center();
  for (const glm::vec3& p : positions)
    s.radius = std::max(s.radius, glm::distance(s.center, glm::dvec3(p)));
  return s;
}

glm::vec3 TriangleMesh::face_normal(size_t t) const {
  const glm::uvec3 tri = triangles[t];
  const glm::dvec3 a(positions[tri.x]), b(positions[tri.y]), c(positions[tri.z]);
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double len = glm::length(n);
  return len > 0.0 ? glm::vec3(n / len) : glm::vec3(0.0f);
}

std::vector<glm::vec4> TriangleMesh::face_normals() const {
  std::vector<glm::vec4> normals(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) normals[t] = glm::vec4(face_normal(t), 0.0f);
  return normals;
}

void TriangleMesh::transform(const glm::dmat4& m) {
  for (glm::vec3& p : positions) p = glm::vec3(m * glm::dvec4(glm::dvec3(p), 1.0));
}

void TriangleMesh::normalize_to_unit_sphere() {
  const BoundingSphere s = bounding_sphere();
  if (s.radius <= 0.0) return;
  for (glm::vec3& p : positions) p = glm::vec3((glm::dvec3(p) - s.center) / s.radius);
}

void TriangleMesh::validate() const {
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::vec3& p = positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw Error(fmt::format("mesh '{}': vertex {} is not finite", name, i));
  }
  const size_t n = positions.size();
  for (size_t t = 0; t < triangles.size(); ++t) {
    const glm::uvec3 tri = triangles[t];
    if (tri.x >= n || tri.y >= n || tri.z >= n)
      throw Error(
          fmt::format("mesh '{}': triangle {} indexes a vertex past the {} vertices", name, t, n));
  }
}

TriangleMesh merge(const std::vector<TriangleMesh>& meshes) {
  TriangleMesh out;
  out.name = "merged";
  for (const TriangleMesh& m : meshes) {
    const auto base = static_cast<uint32_t>(out.positions.size());
    out.positions.insert(out.positions.end(), m.positions.begin(), m.positions.end());
    for (const glm::uvec3& t : m.triangles) out.triangles.push_back(t + glm::uvec3(base));
  }
  return out;
}

}  // namespace occam
