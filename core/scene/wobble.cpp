#include "scene/wobble.h"

#include <array>
#include <cmath>
#include <map>

namespace occam {

std::vector<glm::dvec3> vertex_normals(const TriangleMesh& mesh) {
  // Vertices at the same position share one normal: meshes split at seams (or not welded at all,
  // one vertex per corner) then move as one surface and do not tear apart.
  std::map<std::array<float, 3>, size_t> welded;
  std::vector<size_t> slot(mesh.positions.size());
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3& p = mesh.positions[i];
    slot[i] = welded.emplace(std::array<float, 3>{p.x, p.y, p.z}, welded.size()).first->second;
  }
  std::vector<glm::dvec3> sums(welded.size(), glm::dvec3(0.0));
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
    const glm::dvec3 area_normal = glm::cross(b - a, c - a);  // twice the area, along the normal
    for (int i = 0; i < 3; ++i) sums[slot[t[i]]] += area_normal;
  }
  std::vector<glm::dvec3> normals(mesh.positions.size());
  for (size_t i = 0; i < normals.size(); ++i) {
    const double length = glm::length(sums[slot[i]]);
    normals[i] = length > 0 ? sums[slot[i]] / length : glm::dvec3(0.0);
  }
  return normals;
}

glm::dvec3 wobbled_position(const Wobble& w, const glm::dvec3& position, const glm::dvec3& normal,
                            size_t frame) {
  if (frame == 0) return position;  // the rest shape, exactly
  const double phase = w.wavenumber * position.y;
  const double offset = w.amplitude * (std::sin(phase + w.rate * double(frame)) - std::sin(phase));
  return position + offset * normal;
}

TriangleMesh wobbled(const TriangleMesh& mesh, const std::vector<glm::dvec3>& normals,
                     const Wobble& w, size_t frame) {
  TriangleMesh out = mesh;
  for (size_t i = 0; i < out.positions.size(); ++i)
    out.positions[i] =
        glm::vec3(wobbled_position(w, glm::dvec3(mesh.positions[i]), normals.at(i), frame));
  return out;
}

}  // namespace occam
