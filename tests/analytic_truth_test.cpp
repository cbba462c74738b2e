// Analytic ground truth against an independent float64 brute force on the same implicit
// surfaces, and Embree on the tessellations against the analytic surfaces.
#include <random>

#include <gtest/gtest.h>

#include "groundtruth/analytic_tracer.h"
#include "groundtruth/embree_tracer.h"
#include "groundtruth/ray_sets.h"
#include "scene/object_source.h"
#include "scene/scene.h"
#include "support/report.h"

namespace occam {
namespace {

// The first sign change of the implicit function along the ray, by small steps then bisection:
// slow and independent of the closed forms.
std::optional<double> brute_force_t(const std::vector<AnalyticPrimitive>& shapes, const Ray& ray,
                                    double t_end, double step) {
  const auto inside = [&](double t) {
    for (const AnalyticPrimitive& s : shapes)
      if (implicit_value(s, ray.origin + t * ray.direction) < 0) return true;
    return false;
  };
  if (inside(0)) return std::nullopt;
  for (double t = step; t < t_end; t += step) {
    if (!inside(t)) continue;
    double lo = t - step, hi = t;
    for (int i = 0; i < 80; ++i) (inside(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
    return hi;
  }
  return std::nullopt;
}

// Incoherent rays aimed at the object, as the benchmarks aim them.
std::vector<Ray> rays_at(const std::vector<AnalyticPrimitive>& shapes, size_t count,
                         uint32_t seed) {
  Scene scene;
  for (const AnalyticPrimitive& s : shapes) scene.objects.push_back({"part", tessellate(s, 16)});
  return aimed_rays(scene, count, seed);
}

std::vector<AnalyticPrimitive> shapes_of(const std::string& object) {
  const std::vector<AnalyticPrimitive> shapes = analytic_shapes(object);
  EXPECT_FALSE(shapes.empty()) << object;
  return shapes;
}

class AnalyticTruth : public ::testing::TestWithParam<std::string> {};

TEST_P(AnalyticTruth, AgreesWithAFloat64BruteForce) {
  const std::vector<AnalyticPrimitive> shapes = shapes_of("procedural:" + GetParam());
  size_t hits = 0;
  double worst = 0;
  for (const Ray& ray : rays_at(shapes, 400, 12111)) {
    const Hit exact = trace_analytic(shapes, ray);
    const auto brute = brute_force_t(shapes, ray, 6.0, 2e-4);
    ASSERT_EQ(exact.hit(), brute.has_value()) << "ray from " << ray.origin.x << " " << ray.origin.y;
    if (!brute) continue;
    ++hits;
    worst = std::max(worst, std::abs(exact.t - *brute));
    EXPECT_NEAR(glm::length(exact.normal), 1.0, 1e-6);
  }
  EXPECT_GT(hits, 100u);
  EXPECT_LT(worst, 1e-9);
  RecordProperty("worst_t_difference", testing::sci(worst));
}

INSTANTIATE_TEST_SUITE_P(Procedural, AnalyticTruth,
                         ::testing::Values("sphere", "cube", "torus", "two_spheres",
                                           "pillar_room"));

TEST(AnalyticTruth, GrazingAndInsideRaysStayFinite) {
  const AnalyticPrimitive torus{AnalyticPrimitive::Kind::kTorus, {0.7, 0.3, 0.0}, glm::dmat4(1.0)};
  // Tangent to the tube's top (y = 0.3), from inside the hole, and along the axis.
  for (const Ray& r : {Ray{{-3, 0.3, 0}, {1, 0, 0}}, Ray{{0, 0, 0}, {1, 0, 0}},
                       Ray{{0, -3, 0}, {0, 1, 0}}, Ray{{0.7, 0, 0}, {0, 0, 1}}}) {
    const auto h = intersect(torus, r);
    if (!h) continue;
    EXPECT_TRUE(std::isfinite(h->t));
    EXPECT_TRUE(std::isfinite(h->normal.x) && std::isfinite(h->normal.y));
  }
  EXPECT_FALSE(intersect(torus, Ray{{0, -3, 0}, {0, 1, 0}}));         // through the hole
  const auto inside = intersect(torus, Ray{{0.7, 0, 0}, {1, 0, 0}});  // from the tube's core
  ASSERT_TRUE(inside);
  EXPECT_NEAR(inside->t, 0.3, 1e-12);
}

TEST(AnalyticTruth, EmbreeOnTheTessellationConvergesToTheSurface) {
  // The tessellation's share of every error: finer levels bring Embree's hits onto the surface.
  const std::vector<AnalyticPrimitive> shapes = shapes_of("procedural:torus");
  const std::vector<Ray> rays = rays_at(shapes, 2000, 7);
  double previous = 1e9;
  for (int level : {8, 16, 32, 64}) {
    Scene scene;
    scene.objects.push_back({"torus", tessellate(shapes.front(), level)});
    const EmbreeTracer tracer(scene);
    double sum = 0;
    size_t both = 0;
    for (const Ray& r : rays) {
      const Hit a = trace_analytic(shapes, r), e = tracer.trace(r);
      if (a.hit() && e.hit()) sum += std::abs(a.t - e.t), ++both;
    }
    const double mean = sum / double(both);
    EXPECT_LT(mean, previous) << "level " << level;
    previous = mean;
  }
  EXPECT_LT(previous, 1e-3);
}

}  // namespace
}  // namespace occam
