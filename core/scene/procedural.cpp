#include "scene/procedural.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "util/error.h"

namespace occam {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// Quads of a (u, v) grid. With wrap the last column or row joins the first.
TriangleMesh parametric_grid(int nu, int nv, bool wrap_u, bool wrap_v,
                             const std::function<glm::dvec3(double, double)>& point) {
  TriangleMesh mesh;
  const int cols = wrap_u ? nu : nu + 1;
  const int rows = wrap_v ? nv : nv + 1;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i)
      mesh.positions.emplace_back(point(double(i) / nu, double(j) / nv));
  auto index = [&](int i, int j) { return uint32_t((j % rows) * cols + (i % cols)); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1),
                     d = index(i, j + 1);
      mesh.triangles.emplace_back(a, c, b);
      mesh.triangles.emplace_back(a, d, c);
    }
  return mesh;
}

// Latitude-longitude sphere with fans at the poles, so no triangle is degenerate.
TriangleMesh radial_sphere(int segments, int rings,
                           const std::function<double(const glm::dvec3&)>& radius) {
  if (segments < 3 || rings < 2) throw Error("sphere needs at least 3 segments and 2 rings");
  TriangleMesh mesh;
  auto add = [&](const glm::dvec3& dir) { mesh.positions.emplace_back(dir * radius(dir)); };
  add({0, 1, 0});
  for (int j = 1; j < rings; ++j) {
    const double theta = std::numbers::pi * j / rings;
    for (int i = 0; i < segments; ++i) {
      const double phi = kTwoPi * i / segments;
      add({std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)});
    }
  }
  add({0, -1, 0});
  const auto ring = [&](int j, int i) { return uint32_t(1 + (j - 1) * segments + (i % segments)); };
  const auto south = uint32_t(mesh.positions.size() - 1);
  for (int i = 0; i < segments; ++i) mesh.triangles.emplace_back(0u, ring(1, i + 1), ring(1, i));
  for (int j = 1; j + 1 < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      mesh.triangles.emplace_back(ring(j, i), ring(j, i + 1), ring(j + 1, i + 1));
      mesh.triangles.emplace_back(ring(j, i), ring(j + 1, i + 1), ring(j + 1, i));
    }
  for (int i = 0; i < segments; ++i)
    mesh.triangles.emplace_back(south, ring(rings - 1, i), ring(rings - 1, i + 1));
  return mesh;
}

}  // namespace

TriangleMesh make_sphere(double radius, int segments, int rings) {
  TriangleMesh m = radial_sphere(segments, rings, [radius](const glm::dvec3&) { return radius; });
  m.name = "sphere";
  return m;
}

TriangleMesh make_box(const glm::dvec3& h, int subdivisions) {
  if (subdivisions < 1) throw Error("box needs at least 1 subdivision");
  if (subdivisions == 1) {  // eight shared corners
    TriangleMesh m;
    m.name = "box";
    for (int i = 0; i < 8; ++i)
      m.positions.emplace_back((i & 1 ? h.x : -h.x), (i & 2 ? h.y : -h.y), (i & 4 ? h.z : -h.z));
    // Two outward-facing triangles per face.
    const uint32_t faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                  {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& f : faces) {
      m.triangles.emplace_back(f[0], f[1], f[2]);
      m.triangles.emplace_back(f[0], f[2], f[3]);
    }
    return m;
  }
  // Each face a grid, wound outward: u along the next axis, v along the one after, and the two
  // faces of an axis mirrored.
  std::vector<TriangleMesh> faces;
  for (int axis = 0; axis < 3; ++axis)
    for (const double side : {-1.0, 1.0}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      TriangleMesh face =
          parametric_grid(subdivisions, subdivisions, false, false, [&](double u, double v) {
            glm::dvec3 p;
            p[axis] = side * h[axis];
            p[a] = (2.0 * u - 1.0) * h[a];
            p[b] = (2.0 * v - 1.0) * h[b];
            return p;
          });
      if (side > 0)
        for (glm::uvec3& t : face.triangles) std::swap(t.y, t.z);
      faces.push_back(std::move(face));
    }
  TriangleMesh m = merge(faces);
  m.name = "box";
  return m;
}

TriangleMesh make_torus(double major, double minor, int segments, int sides) {
  if (segments < 3 || sides < 3) throw Error("torus needs at least 3 segments and 3 sides");
  TriangleMesh m = parametric_grid(segments, sides, true, true, [&](double u, double v) {
    const double phi = kTwoPi * u, theta = kTwoPi * v;
    const double r = major + minor * std::cos(theta);
    return glm::dvec3(r * std::cos(phi), minor * std::sin(theta), r * std::sin(phi));
  });
  m.name = "torus";
  return m;
}

TriangleMesh make_plane(double size, int subdivisions) {
  if (subdivisions < 1) throw Error("plane needs at least 1 subdivision");
  TriangleMesh m = parametric_grid(
      subdivisions, subdivisions, false, false,
      [&](double u, double v) { return glm::dvec3((u - 0.5) * size, 0.0, (v - 0.5) * size); });
  m.name = "plane";
  return m;
}

TriangleMesh make_bumpy_sphere(size_t min_triangles, double radius, double amplitude) {
  // A lat-long sphere has 2 * segments * (rings - 1) triangles; keep segments = 2 * rings.
  int rings = 2;
  while (size_t(4) * rings * (rings - 1) < min_triangles) ++rings;
  TriangleMesh m = radial_sphere(2 * rings, rings, [&](const glm::dvec3& d) {
    return radius *
           (1.0 + amplitude * std::sin(5.0 * d.x) * std::sin(7.0 * d.y) * std::sin(6.0 * d.z));
  });
  m.name = "bumpy_sphere";
  return m;
}

}  // namespace occam
