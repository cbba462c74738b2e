#include "groundtruth/brute_force_tracer.h"

#include <cmath>

namespace occam {

Hit BruteForceTracer::trace(const Ray& ray) const {
  Hit best;
  best.t = ray.t_max;
  for (size_t o = 0; o < scene_.objects.size(); ++o) {
    const TriangleMesh& mesh = scene_.objects[o].mesh;
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const glm::uvec3 tri = mesh.triangles[t];
      const glm::dvec3 a(mesh.positions[tri.x]), b(mesh.positions[tri.y]), c(mesh.positions[tri.z]);
      // Moller-Trumbore in double.
      const glm::dvec3 e1 = b - a, e2 = c - a;
      const glm::dvec3 p = glm::cross(ray.direction, e2);
      const double det = glm::dot(e1, p);
      if (det == 0.0) continue;
      const double inv = 1.0 / det;
      const glm::dvec3 s = ray.origin - a;
      const double u = glm::dot(s, p) * inv;
      if (u < 0.0 || u > 1.0) continue;
      const glm::dvec3 q = glm::cross(s, e1);
      const double v = glm::dot(ray.direction, q) * inv;
      if (v < 0.0 || u + v > 1.0) continue;
      const double dist = glm::dot(e2, q) * inv;
      if (dist > ray.t_min && dist < best.t) {
        best.t = dist;
        best.object = uint32_t(o);
        best.triangle = uint32_t(t);
        best.normal = glm::vec3(glm::normalize(glm::cross(e1, e2)));
      }
    }
  }
  if (!best.hit()) best.t = std::numeric_limits<double>::infinity();
  return best;
}

}  // namespace occam
