#include <gtest/gtest.h>

#include <map>
#include <tuple>

#include "scene/procedural.h"
#include "scene/uniform_subdivision.h"
#include "util/error.h"

namespace occam {
namespace {

double area(const TriangleMesh& mesh, size_t t) {
  const glm::uvec3 i = mesh.triangles[t];
  const glm::dvec3 a = mesh.positions[i.x], b = mesh.positions[i.y], c = mesh.positions[i.z];
  return 0.5 * glm::length(glm::cross(b - a, c - a));
}

double total_area(const TriangleMesh& mesh) {
  double sum = 0;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) sum += area(mesh, t);
  return sum;
}

// Each undirected edge's uses, counted per direction, with vertices identified by position
// (so that a mesh whose triangles do not share indices is judged by its geometry).
using Corner = std::tuple<float, float, float>;
std::map<std::pair<Corner, Corner>, int> directed_edges(const TriangleMesh& mesh) {
  std::map<std::pair<Corner, Corner>, int> uses;
  auto corner = [&](uint32_t v) {
    const glm::vec3 p = mesh.positions[v];
    return Corner{p.x, p.y, p.z};
  };
  for (const glm::uvec3& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) ++uses[{corner(t[e]), corner(t[(e + 1) % 3])}];
  return uses;
}

// Closed and crack-free: every directed edge once, and its reverse once.
void expect_closed(const TriangleMesh& mesh) {
  const auto uses = directed_edges(mesh);
  for (const auto& [edge, count] : uses) {
    ASSERT_EQ(count, 1);
    const auto reverse = uses.find({edge.second, edge.first});
    ASSERT_NE(reverse, uses.end()) << "an edge with one triangle: a crack or a hole";
  }
}

// Every triangle on its own: no shared indices, as meshes with split seams have.
TriangleMesh unwelded(const TriangleMesh& mesh) {
  TriangleMesh out;
  for (const glm::uvec3& t : mesh.triangles) {
    const uint32_t base = uint32_t(out.positions.size());
    for (int c = 0; c < 3; ++c) out.positions.push_back(mesh.positions[t[c]]);
    out.triangles.emplace_back(base, base + 1, base + 2);
  }
  return out;
}

TEST(UniformSubdivision, SplitsEachTriangleIntoSplitsSquared) {
  const TriangleMesh box = make_box({1.0, 0.5, 0.25});
  for (int splits = 1; splits <= 5; ++splits)
    EXPECT_EQ(subdivide_uniform(box, splits).triangle_count(),
              box.triangle_count() * splits * splits);
  // The midpoint split quadruples the count per level.
  const TriangleMesh once = subdivide_uniform(box, 2);
  EXPECT_EQ(subdivide_uniform(once, 2).triangle_count(), 4 * once.triangle_count());
}

TEST(UniformSubdivision, SharesEdgeVerticesBetweenTriangles) {
  const TriangleMesh sphere = make_sphere(1.0, 12, 8);
  const size_t edges = directed_edges(sphere).size() / 2;
  for (int splits : {2, 3, 6}) {
    const TriangleMesh fine = subdivide_uniform(sphere, splits);
    const size_t n = size_t(splits);
    EXPECT_EQ(fine.positions.size(), sphere.positions.size() + edges * (n - 1) +
                                         sphere.triangle_count() * (n - 1) * (n - 2) / 2);
  }
}

TEST(UniformSubdivision, KeepsTheSurface) {
  const TriangleMesh bumpy = make_bumpy_sphere(2000);
  for (int splits : {2, 3, 7}) {
    const TriangleMesh fine = subdivide_uniform(bumpy, splits);
    EXPECT_NEAR(total_area(fine), total_area(bumpy), 1e-5 * total_area(bumpy));
    EXPECT_TRUE(fine.bounds().lo == bumpy.bounds().lo);
    EXPECT_TRUE(fine.bounds().hi == bumpy.bounds().hi);
    // No degenerate triangle, and each faces as its parent does (parent t yields splits² in a row).
    for (size_t t = 0; t < fine.triangle_count(); ++t) {
      ASSERT_GT(area(fine, t), 0.0) << "triangle " << t;
      const size_t parent = t / size_t(splits * splits);
      ASSERT_GT(glm::dot(fine.face_normal(t), bumpy.face_normal(parent)), 0.999f) << t;
    }
  }
}

TEST(UniformSubdivision, ClosedMeshStaysClosed) {
  const TriangleMesh sphere = make_sphere(1.0, 12, 8);
  expect_closed(sphere);
  for (int splits : {2, 3, 5}) {
    expect_closed(subdivide_uniform(sphere, splits));
    // Seams (equal positions under different indices) get the same edge points on both sides.
    expect_closed(subdivide_uniform(unwelded(sphere), splits));
  }
}

TEST(UniformSubdivision, SplitsForACount) {
  EXPECT_EQ(splits_for_triangles(3732, 1000), 1);
  EXPECT_EQ(splits_for_triangles(3732, 3732), 1);
  EXPECT_EQ(splits_for_triangles(3732, 3733), 2);
  const int splits = splits_for_triangles(3732, 10000000);
  EXPECT_GE(3732u * splits * splits, 10000000u);
  EXPECT_LT(3732u * (splits - 1) * (splits - 1), 10000000u);
  EXPECT_THROW(splits_for_triangles(0, 10), Error);
}

TEST(UniformSubdivision, RejectsBadSplits) {
  const TriangleMesh box = make_box({1, 1, 1});
  EXPECT_THROW(subdivide_uniform(box, 0), Error);
  EXPECT_THROW(subdivide_uniform(box, 1 << 16), Error);  // 12 * 2^32 triangles
}

}  // namespace
}  // namespace occam
