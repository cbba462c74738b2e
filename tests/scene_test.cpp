#include <filesystem>
#include <fstream>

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
