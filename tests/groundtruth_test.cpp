// Embree against the float64 brute force on real meshes: the ground truth is checked too.
#include <random>

#include <gtest/gtest.h>

#include "groundtruth/brute_force_tracer.h"
#include "groundtruth/embree_tracer.h"
#include "groundtruth/ray_sets.h"
#include "scene/mesh_import.h"
#include "scene/procedural.h"
#include "support/report.h"

namespace occam {
namespace {

// Embree traces in float: give both tracers the same float-representable ray, so what is compared
// is arithmetic, not the rounding of the input (which moves edge grazes across edges of open
// meshes).
std::vector<Ray> float_representable(std::vector<Ray> rays) {
  for (Ray& r : rays) {
    r.origin = glm::dvec3(glm::vec3(r.origin));
    r.direction = glm::dvec3(glm::vec3(r.direction));
  }
  return rays;
}

class EmbreeAgainstBruteForce : public ::testing::TestWithParam<const char*> {};

TEST_P(EmbreeAgainstBruteForce, SameHitsAndDistancesOnTenThousandRays) {
  Scene scene;
  scene.objects.push_back({GetParam(), load_mesh(GetParam())});
  const EmbreeTracer embree(scene);
  const BruteForceTracer brute(scene);
  const std::vector<Ray> rays = float_representable(aimed_rays(scene, 10000, 12111, 2.5));
  std::vector<Hit> hits(rays.size());
  embree.trace(rays, hits);

  size_t agree = 0, both = 0;
  double worst = 0.0;
  for (size_t i = 0; i < rays.size(); ++i) {
    const Hit exact = brute.trace(rays[i]);
    agree += exact.hit() == hits[i].hit();
    if (exact.hit() && hits[i].hit()) {
      ++both;
      const double rel = std::abs(hits[i].t - exact.t) / exact.t;
      worst = std::max(worst, rel);
    }
  }
  EXPECT_EQ(agree, rays.size()) << "hit/miss disagreements: " << rays.size() - agree;
  EXPECT_GT(both, rays.size() / 4) << "too few hits to say anything";
  EXPECT_LT(worst, 1e-4) << "worst relative t error";
  RecordProperty("hits", int(both));
  RecordProperty("worst_relative_t_error", occam::testing::sci(worst));
}

INSTANTIATE_TEST_SUITE_P(RealMeshes, EmbreeAgainstBruteForce,
                         ::testing::Values("assimp:PLY/Wuson.ply", "assimp:OBJ/spider.obj"));

// The memory monitor sees the BVH: more triangles, more bytes, at least the vertex and index
// data the tracer hands Embree.
TEST(EmbreeTracer, DeviceBytesGrowWithTheMesh) {
  size_t last = 0;
  for (size_t triangles : {2000u, 20000u, 200000u}) {
    Scene scene;
    scene.objects.push_back({"ball", make_bumpy_sphere(triangles, 1.0, 0.1)});
    const EmbreeTracer tracer(scene);
    const TriangleMesh& mesh = scene.objects[0].mesh;
    EXPECT_GE(tracer.device_bytes(), mesh.triangles.size() * 12 + mesh.positions.size() * 12);
    EXPECT_GT(tracer.device_bytes(), last);
    last = tracer.device_bytes();
  }
  RecordProperty("bytes_at_200k_triangles", std::to_string(last));
}

TEST(EmbreeTracer, MissesReportNoObjectAndInfiniteDistanceNeverLeaks) {
  Scene scene;
  scene.objects.push_back({"box", load_mesh("assimp:OBJ/box.obj")});
  const EmbreeTracer embree(scene);
  const Hit miss = embree.trace(Ray{{0, 0, 10}, {0, 0, 1}});
  EXPECT_FALSE(miss.hit());
  const Hit hit = embree.trace(Ray{{0, 0, 10}, {0, 0, -1}});
  ASSERT_TRUE(hit.hit());
  EXPECT_TRUE(std::isfinite(hit.t));
  EXPECT_NEAR(glm::length(hit.normal), 1.0f, 1e-5f);
}

}  // namespace
}  // namespace occam
