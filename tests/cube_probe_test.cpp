// The cube-map methods besides envmap against objects whose hits Embree knows: parallax_cube with
// the object's bounds as proxy answers it where envmap is off by the ray origin's offset,
// distance_impostor's secant converges to it, and the CPU lookups agree with envmap.comp.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "groundtruth/embree_tracer.h"
#include "intersect/environment_map.h"
#include "intersect/gpu_intersect.h"
#include "scene/procedural.h"
#include "support/gpu.h"
#include "support/report.h"

namespace occam {
namespace {

class CubeProbes : public testing::GpuTest {
 protected:
  // `object` moved 1.5 along x from the cube's centre, and rays from 0.3 off the centre (as from a
  // reflector's surface) towards the square of half side `aim` across x = `aim_x`.
  void build(TriangleMesh object, double aim_x = 1.5, double aim = 0.55) {
    object.transform(make_transform({1.5, 0, 0}, {0, 1, 0}, 0.0, 1.0));
    scene_.objects.push_back({"object", std::move(object)});
    tracer_ = std::make_unique<EmbreeTracer>(scene_);
    map_ = std::make_unique<EnvironmentMap>(context(), scene_, glm::dvec3(0.0), 128, 100.0);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-aim, aim);
    const glm::dvec3 origin(0, 0.3, 0);
    for (int i = 0; i < 4000; ++i)
      rays_.push_back({origin, glm::normalize(glm::dvec3(aim_x, u(rng), u(rng)) - origin)});
  }
  void build_ball() { build(make_sphere(0.5, 96, 48)); }

  CubeQuery query(Method m, const CubeProbeSettings& settings = {}) const {
    return cube_query(m, settings, scene_.bounding_sphere(), scene_.bounds());
  }

  struct Score {
    double mean_error = 0, max_error = 0;  // from the true hit, over the rays both hit
    size_t both = 0, truth_only = 0, answer_only = 0;
  };

  Score score(const CubeQuery& q) const {
    std::vector<RayOutcome> out(rays_.size());
    map_->lookup(rays_, out, q);
    Score s;
    double sum = 0;
    for (size_t i = 0; i < rays_.size(); ++i) {
      const Hit truth = tracer_->trace(rays_[i]);
      if (truth.hit() != out[i].hit()) {
        (truth.hit() ? s.truth_only : s.answer_only) += 1;
        continue;
      }
      if (!truth.hit()) continue;
      const glm::dvec3 exact = rays_[i].origin + truth.t * rays_[i].direction;
      const double error = glm::distance(glm::dvec3(out[i].position), exact);
      sum += error;
      s.max_error = std::max(s.max_error, error);
      ++s.both;
    }
    s.mean_error = s.both ? sum / double(s.both) : 0;
    return s;
  }

  Scene scene_;
  std::unique_ptr<EmbreeTracer> tracer_;
  std::unique_ptr<EnvironmentMap> map_;
  std::vector<Ray> rays_;
};

// A face texel's footprint at the object's distance: 2 * 1.5 / 128.
constexpr double kTexelAtTheBall = 2.0 * 1.5 / 128.0;

TEST_F(CubeProbes, ParallaxCubeWithTheBoundingSphereAnswersTheBallWhereEnvmapIsOff) {
  build_ball();
  const Score envmap = score(query(Method::kEnvmap));
  const Score parallax = score(query(Method::kParallaxCube));
  ASSERT_GT(envmap.both, 1000u);
  ASSERT_GT(parallax.both, 1000u);
  // The proxy is the ball up to its tessellation, so the corrected direction meets the stored
  // surface where the ray does: within a texel, where envmap answers many texels off.
  EXPECT_LT(parallax.mean_error, kTexelAtTheBall);
  EXPECT_GT(envmap.mean_error, 5.0 * kTexelAtTheBall);
  // Hits and misses as the truth's but at the silhouette's texels (measured 2.5% of the rays,
  // where envmap disagrees on 42%).
  EXPECT_LT(parallax.truth_only + parallax.answer_only, rays_.size() / 25);
  EXPECT_LT(parallax.truth_only + parallax.answer_only,
            (envmap.truth_only + envmap.answer_only) / 10);
  // The box proxy is looser around a ball; it still corrects most of envmap's offset.
  CubeProbeSettings box;
  box.proxy = ProbeProxy::kBox;
  const Score boxed = score(query(Method::kParallaxCube, box));
  EXPECT_LT(boxed.mean_error, 0.5 * envmap.mean_error);
  EXPECT_GT(boxed.mean_error, parallax.mean_error);
  RecordProperty("mean_error_envmap_sphere_box", testing::sci(envmap.mean_error) + " " +
                                                     testing::sci(parallax.mean_error) + " " +
                                                     testing::sci(boxed.mean_error));
}

TEST_F(CubeProbes, ParallaxCubeMissesWhereTheRayMissesTheProxy) {
  build_ball();
  const Ray away{{0, 0.3, 0}, {-1, 0, 0}};
  EXPECT_EQ(map_->lookup(away, query(Method::kParallaxCube)).reason, EndReason::kMissedBounds);
}

TEST_F(CubeProbes, OnAFaceSquareToTheCubeBothAnswerTheExactPoint) {
  // A box's face at x = 1 is square to the cube's +x face, so every texel there stores its exact
  // depth: the distance along any direction is exact, and so is the ratio's root the secant
  // converges to; the proxy box is the box, so parallax_cube's corrected direction meets the
  // face where the ray does. What is left is float rounding. envmap is off by the origin's offset.
  build(make_box({0.5, 0.5, 0.5}), 1.0, 0.4);
  CubeProbeSettings box;
  box.proxy = ProbeProxy::kBox;
  const Score envmap = score(query(Method::kEnvmap));
  const Score parallax = score(query(Method::kParallaxCube, box));
  const Score distance = score(query(Method::kDistanceImpostor));
  for (const Score* s : {&parallax, &distance}) {
    EXPECT_EQ(s->both, rays_.size());
    EXPECT_EQ(s->truth_only + s->answer_only, 0u);
  }
  EXPECT_GT(envmap.truth_only, rays_.size() / 10);  // it looks past the face's edge
  EXPECT_LT(parallax.max_error, 1e-4);
  EXPECT_LT(distance.max_error, 1e-4);
  EXPECT_GT(envmap.mean_error, 5.0 * kTexelAtTheBall);
  RecordProperty("max_error_envmap_parallax_distance", testing::sci(envmap.max_error) + " " +
                                                           testing::sci(parallax.max_error) + " " +
                                                           testing::sci(distance.max_error));
}

TEST_F(CubeProbes, DistanceImpostorFindsTheBallWithinATexel) {
  build_ball();
  const Score envmap = score(query(Method::kEnvmap));
  const Score distance = score(query(Method::kDistanceImpostor));
  ASSERT_GT(distance.both, 1000u);
  // Its root lies on the stored surface, flat across each texel: the ball's within a texel's
  // depth step (measured 0.2 texel).
  EXPECT_LT(distance.mean_error, 0.5 * kTexelAtTheBall);
  // Hits and misses as the truth's but at the silhouette's texels (measured 2.3% of the rays,
  // where envmap disagrees on 42%).
  EXPECT_LT(distance.truth_only + distance.answer_only, rays_.size() / 25);
  EXPECT_LT(distance.truth_only + distance.answer_only,
            (envmap.truth_only + envmap.answer_only) / 10);
  RecordProperty("mean_error", testing::sci(distance.mean_error));
}

TEST_F(CubeProbes, CpuAndVulkanTwinsAgree) {
  build_ball();
  GpuEnvironmentMap gpu(context(), *map_);
  CubeProbeSettings box;
  box.proxy = ProbeProxy::kBox;
  std::vector<std::vector<RayOutcome>> answers;
  for (const CubeQuery& q : {query(Method::kEnvmap), query(Method::kParallaxCube),
                             query(Method::kParallaxCube, box), query(Method::kDistanceImpostor)}) {
    SCOPED_TRACE(std::string(method_name(q.method)) + " " + std::string(probe_proxy_name(q.proxy)));
    std::vector<RayOutcome> cpu(rays_.size()), device(rays_.size());
    map_->lookup(rays_, cpu, q);
    gpu.run(rays_, device, q);
    size_t agree = 0, hits = 0;
    for (size_t i = 0; i < rays_.size(); ++i) {
      hits += cpu[i].hit();
      agree += cpu[i].reason == device[i].reason && cpu[i].texel == device[i].texel &&
               glm::distance(cpu[i].position, device[i].position) < 1e-3f;
    }
    EXPECT_GT(hits, rays_.size() / 2);
    EXPECT_GE(double(agree), 0.99 * double(rays_.size()));
    RecordProperty(std::string(method_name(q.method)) + "_" +
                       std::string(probe_proxy_name(q.proxy)) + "_agreement",
                   testing::sci(double(agree) / double(rays_.size())));
    answers.push_back(std::move(device));
  }
  // Each query answers unlike the others: a kernel that ran another method would show.
  for (size_t a = 0; a < answers.size(); ++a)
    for (size_t b = a + 1; b < answers.size(); ++b) EXPECT_NE(answers[a], answers[b]) << a << b;
}

}  // namespace
}  // namespace occam
