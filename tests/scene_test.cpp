#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "scene/mesh_import.h"
#include "scene/procedural.h"
#include "scene/scene.h"
#include "util/error.h"

namespace occam {
namespace {

class MeshFormats : public ::testing::TestWithParam<std::pair<const char*, size_t>> {};

TEST_P(MeshFormats, LoadsTriangles) {
  const auto [name, triangles] = GetParam();
  const TriangleMesh mesh = load_mesh(name);
  EXPECT_EQ(mesh.triangle_count(), triangles);
  EXPECT_NO_THROW(mesh.validate());
  EXPECT_GT(mesh.bounding_sphere().radius, 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    Assimp, MeshFormats,
    ::testing::Values(std::pair{"assimp:PLY/Wuson.ply", size_t(3732)},
                      std::pair{"assimp:OBJ/spider.obj", size_t(1368)},
                      std::pair{"assimp:glTF2/BoxTextured-glTF/BoxTextured.gltf", size_t(12)}));

TEST(MeshImport, MissingFileNamesThePath) {
  try {
    load_mesh("/no/such/mesh.ply");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/no/such/mesh.ply"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
}

TEST(MeshImport, GarbageFileIsAnErrorNotACrash) {
  const auto path = std::filesystem::temp_directory_path() / "occam_garbage_mesh.ply";
  std::ofstream(path)
      << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1 2\nnonsense\n";
  EXPECT_THROW(load_mesh(path.string()), Error);
  std::filesystem::remove(path);
}

// A sphere written as COLLADA: its vertices near the file's origin, placed by the node's
// translation.
std::filesystem::path write_collada_sphere(const TriangleMesh& sphere, const glm::dvec3& offset,
                                           const glm::dvec3& stored_at, const std::string& stem) {
  std::string coords, indices;
  for (const glm::vec3& p : sphere.positions)
    coords += fmt::format("{} {} {} ", double(p.x) + stored_at.x, double(p.y) + stored_at.y,
                          double(p.z) + stored_at.z);
  for (const glm::uvec3& t : sphere.triangles) indices += fmt::format("{} {} {} ", t.x, t.y, t.z);
  const auto path = std::filesystem::temp_directory_path() / (stem + ".dae");
  std::ofstream(path) << fmt::format(
      R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
<library_geometries><geometry id="g"><mesh>
<source id="p"><float_array id="pa" count="{0}">{1}</float_array>
<technique_common><accessor source="#pa" count="{2}" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
<triangles count="{3}"><input semantic="VERTEX" source="#v" offset="0"/><p>{4}</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="n"><translate>{5} {6} {7}</translate><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)",
      3 * sphere.positions.size(), coords, sphere.positions.size(), sphere.triangles.size(),
      indices, offset.x, offset.y, offset.z);
  return path;
}

TEST(MeshImport, FarFromTheOriginNormalizesInDoubleAndWarnsOfStoredRounding) {
  const TriangleMesh sphere = make_sphere(1.0, 24, 12);
  // Placed 1e6 out by its node: float32 arithmetic would round it to 1/16, in double it is exact.
  const auto placed =
      write_collada_sphere(sphere, glm::dvec3(1e6), glm::dvec3(0), "occam_far_node");
  std::vector<std::string> warnings;
  const TriangleMesh m = load_mesh(placed.string(), {.normalize_to_unit_sphere = true}, &warnings);
  ASSERT_EQ(m.positions.size(), sphere.positions.size());
  TriangleMesh expected = sphere;
  expected.normalize_to_unit_sphere();
  double worst = 0;  // assimp may reorder vertices: the nearest expected one
  for (const glm::vec3& p : m.positions) {
    double nearest = 1e9;
    for (const glm::vec3& q : expected.positions)
      nearest = std::min(nearest, double(glm::distance(p, q)));
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  // Stored 1e6 out in the file itself: float32 storage has rounded it already; say so.
  const auto stored =
      write_collada_sphere(sphere, glm::dvec3(0), glm::dvec3(1e6), "occam_far_stored");
  load_mesh(stored.string(), {.normalize_to_unit_sphere = true}, &warnings);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("rounded to 0.031 bounding radii"), std::string::npos) << warnings[0];
  std::filesystem::remove(placed);
  std::filesystem::remove(stored);
}

TEST(Procedural, ShapesAreClosedAndSized) {
  const TriangleMesh sphere = make_sphere(2.0, 32, 16);
  EXPECT_NEAR(sphere.bounding_sphere().radius, 2.0, 1e-5);
  EXPECT_EQ(sphere.triangle_count(), size_t(2 * 32 * 15));
  EXPECT_EQ(make_box({1, 2, 3}).triangle_count(), 12u);
  const TriangleMesh grid = make_box({1, 2, 3}, 4);
  EXPECT_EQ(grid.triangle_count(), 6u * 2 * 16);
  // The same box: every vertex on its surface, every face normal pointing out.
  const std::vector<glm::vec4> normals = grid.face_normals();
  for (size_t t = 0; t < grid.triangles.size(); ++t) {
    const glm::vec3 c = (grid.positions[grid.triangles[t].x] + grid.positions[grid.triangles[t].y] +
                         grid.positions[grid.triangles[t].z]) /
                        3.0f;
    EXPECT_GT(glm::dot(glm::vec3(normals[t]), c), 0.0f) << t;
  }
  const TriangleMesh torus = make_torus(1.0, 0.25, 48, 16);
  EXPECT_NEAR(torus.bounds().extent().x, 2.5, 1e-3);
  EXPECT_NEAR(torus.bounds().extent().y, 0.5, 1e-3);
  EXPECT_EQ(make_plane(2.0, 4).triangle_count(), 32u);
  for (const TriangleMesh* m : {&sphere, &torus}) {
    for (size_t t = 0; t < m->triangle_count(); ++t)
      ASSERT_GT(glm::length(m->face_normal(t)), 0.5f) << m->name << " " << t;
  }
}

TEST(Procedural, BumpySphereReachesAnyTriangleCount) {
  for (size_t n : {1000u, 10000u, 100000u}) {
    const TriangleMesh m = make_bumpy_sphere(n);
    EXPECT_GE(m.triangle_count(), n);
    EXPECT_LT(m.triangle_count(), n + n / 5 + 100);
  }
}

TEST(Scene, TransformsAndMergesObjects) {
  Scene scene;
  scene.objects.push_back({"a", make_box({1, 1, 1})});
  TriangleMesh b = make_box({1, 1, 1});
  b.transform(make_transform({10, 0, 0}, {0, 1, 0}, 90.0, 2.0));
  scene.objects.push_back({"b", b});
  EXPECT_NEAR(scene.bounds().hi.x, 12.0, 1e-5);
  EXPECT_EQ(scene.merged_mesh().triangle_count(), 24u);
  EXPECT_EQ(scene.object_of_triangle()[13], 1u);
}

}  // namespace
}  // namespace occam
