// Embree against the float64 brute force on real meshes: the ground truth is checked too.
#include <random>

#include <gtest/gtest.h>

#include "groundtruth/brute_force_tracer.h"
#include "groundtruth/embree_tracer.h"
#include "scene/mesh_import.h"

namespace occam {
namespace {

// Rays from a sphere around the mesh aimed at random points of its box: mostly hits, with
// silhouette grazes among them, and some misses.
std::vector<Ray> aimed_rays(const Scene& scene, size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Bounds3 box = scene.bounds();
  const BoundingSphere sphere = scene.bounding_sphere();
  std::vector<Ray> rays(count);
  for (Ray& r : rays) {
    const double z = 2 * u(rng) - 1, phi = 2 * 3.14159265358979 * u(rng);
    const glm::dvec3 dir(std::sqrt(1 - z * z) * std::cos(phi), z,
                         std::sqrt(1 - z * z) * std::sin(phi));
    r.origin = sphere.center + 2.5 * sphere.radius * dir;
    const glm::dvec3 target = box.lo + (box.hi - box.lo) * glm::dvec3(u(rng), u(rng), u(rng));
    r.direction = glm::normalize(target - r.origin);
  }
  return rays;
}

class EmbreeAgainstBruteForce : public ::testing::TestWithParam<const char*> {};

TEST_P(EmbreeAgainstBruteForce, SameHitsAndDistancesOnTenThousandRays) {
  Scene scene;
  scene.objects.push_back({GetParam(), load_mesh(GetParam())});
  const EmbreeTracer embree(scene);
  const BruteForceTracer brute(scene);
  const std::vector<Ray> rays = aimed_rays(scene, 10000, 12111);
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
  RecordProperty("worst_relative_t_error", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(RealMeshes, EmbreeAgainstBruteForce,
                         ::testing::Values("assimp:PLY/Wuson.ply", "assimp:OBJ/spider.obj"));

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
