#include "scene/wobble.h"

#include <cmath>

namespace occam {

std::vector<glm::dvec3> vertex_normals(const TriangleMesh& mesh) {
  std::vector<glm::dvec3> normals(mesh.positions.size(), glm::dvec3(0.0));
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
    const glm::dvec3 area_normal = glm::cross(b - a, c - a);  // twice the area, along the normal
    for (int i = 0; i < 3; ++i) normals[t[i]] += area_normal;
  }
  for (glm::dvec3& n : normals) {
    const double length = glm::length(n);
    n = length > 0 ? n / length : glm::dvec3(0.0);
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
