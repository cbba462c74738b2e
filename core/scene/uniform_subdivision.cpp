#include "scene/uniform_subdivision.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

#include <fmt/format.h>

#include "util/error.h"

namespace occam {
namespace {

// The first of an edge's splits - 1 new vertices and the end they are numbered from.
struct EdgePoints {
  uint32_t first;
  uint32_t from;
};

uint64_t edge_key(uint32_t a, uint32_t b) {
  return a < b ? (uint64_t(a) << 32) | b : (uint64_t(b) << 32) | a;
}

// A weighted sum in double. Symmetric in its terms (a zero weight adds an exact zero), so both
// triangles of a seam (equal positions under different indices) get bit-equal edge points.
glm::vec3 blend(const glm::vec3& p, double wp, const glm::vec3& q, double wq, const glm::vec3& r,
                double wr) {
  return glm::vec3(glm::dvec3(p) * wp + glm::dvec3(q) * wq + glm::dvec3(r) * wr);
}

class Subdivider {
 public:
  Subdivider(const TriangleMesh& mesh, int splits) : in_(mesh), n_(splits) {
    out_.name = mesh.name;
    out_.positions = mesh.positions;
  }

  TriangleMesh run() {
    const uint32_t n = uint32_t(n_);
    std::vector<uint32_t> lattice;
    for (const glm::uvec3& t : in_.triangles) {
      // Lattice point (i, j) weighs corner b by i / n, c by j / n and a by the rest.
      lattice.assign(size_t(n + 1) * (n + 1), 0);
      auto at = [&](uint32_t i, uint32_t j) -> uint32_t& { return lattice[j * (n + 1) + i]; };
      for (uint32_t j = 0; j <= n; ++j)
        for (uint32_t i = 0; i + j <= n; ++i) at(i, j) = point(t, i, j);
      for (uint32_t j = 0; j < n; ++j)
        for (uint32_t i = 0; i + j < n; ++i) {
          out_.triangles.emplace_back(at(i, j), at(i + 1, j), at(i, j + 1));
          if (i + j + 1 < n)
            out_.triangles.emplace_back(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
        }
    }
    return std::move(out_);
  }

 private:
  uint32_t point(const glm::uvec3& t, uint32_t i, uint32_t j) {
    const uint32_t n = uint32_t(n_);
    const uint32_t k = n - i - j;  // weight of corner a
    if (k == n) return t.x;
    if (i == n) return t.y;
    if (j == n) return t.z;
    if (j == 0) return edge_point(t.x, t.y, i);
    if (k == 0) return edge_point(t.y, t.z, j);
    if (i == 0) return edge_point(t.x, t.z, j);
    const double inv = 1.0 / n_;
    out_.positions.push_back(blend(in_.positions[t.x], k * inv, in_.positions[t.y], i * inv,
                                   in_.positions[t.z], j * inv));
    return uint32_t(out_.positions.size() - 1);
  }

  // The vertex `step` / n of the way from u to v.
  uint32_t edge_point(uint32_t u, uint32_t v, uint32_t step) {
    auto [it, inserted] = edges_.try_emplace(edge_key(u, v), EdgePoints{0, u});
    if (inserted) {
      it->second.first = uint32_t(out_.positions.size());
      const double inv = 1.0 / n_;
      for (int s = 1; s < n_; ++s)
        out_.positions.push_back(
            blend(in_.positions[u], (n_ - s) * inv, in_.positions[v], s * inv, glm::vec3(0), 0.0));
    }
    const EdgePoints& e = it->second;
    const uint32_t s = e.from == u ? step : uint32_t(n_) - step;
    return e.first + s - 1;
  }

  const TriangleMesh& in_;
  int n_;
  TriangleMesh out_;
  std::unordered_map<uint64_t, EdgePoints> edges_;
};

}  // namespace

TriangleMesh subdivide_uniform(const TriangleMesh& mesh, int splits) {
  if (splits < 1)
    throw Error(fmt::format("subdivide_uniform: splits must be >= 1, got {}", splits));
  const double n = splits;
  // Vertices at most: the corners, splits - 1 per edge (at most three per triangle) and the
  // interior points.
  const double vertices = double(mesh.positions.size()) +
                          double(mesh.triangle_count()) * (3 * (n - 1) + (n - 1) * (n - 2) / 2);
  if (double(mesh.triangle_count()) * n * n > double(std::numeric_limits<uint32_t>::max()) ||
      vertices > double(std::numeric_limits<uint32_t>::max()))
    throw Error(fmt::format("subdivide_uniform: {} triangles split {} ways exceed 32-bit indices",
                            mesh.triangle_count(), splits));
  if (splits == 1) return mesh;
  return Subdivider(mesh, splits).run();
}

int splits_for_triangles(size_t triangles, size_t min_triangles) {
  if (triangles == 0) throw Error("splits_for_triangles: the mesh has no triangles");
  int splits = std::max(1, int(std::ceil(std::sqrt(double(min_triangles) / double(triangles)))));
  while (triangles * size_t(splits) * size_t(splits) < min_triangles) ++splits;  // rounding
  return splits;
}

}  // namespace occam
