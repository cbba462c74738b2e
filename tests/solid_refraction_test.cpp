// The exact path through solid glass (refract/solid_refraction.h): the glass sphere against its
// closed form, index 1 against the straight path, and the stiff cases (critical angle, grazing
// entry, the centre, total internal reflection up to the bounce limit), each ending with a
// stated reason and no NaN.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "groundtruth/embree_tracer.h"
#include "refract/solid_refraction.h"
#include "scene/procedural.h"
#include "scene/scene.h"
#include "support/glass_sphere.h"
#include "util/error.h"

namespace occam {
namespace {

using testing::closed_form_exit;
using testing::kPi;
using testing::sphere_at;
using testing::SphereExit;

AnalyticPrimitive box(const glm::dvec3& half_extents) {
  AnalyticPrimitive b;
  b.kind = AnalyticPrimitive::Kind::kBox;
  b.size = half_extents;
  return b;
}

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Rays from a point outside towards random points of the sphere's disc, impact parameter up to
// `max_impact` radii.
std::vector<Ray> rays_at_sphere(const glm::dvec3& centre, double radius, double max_impact,
                                size_t count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Ray> rays;
  for (size_t k = 0; k < count; ++k) {
    const glm::dvec3 origin = centre + glm::dvec3(u(rng) - 0.5, u(rng) - 0.5, 4.0);
    const glm::dvec3 to_c = glm::normalize(centre - origin);
    const glm::dvec3 a = glm::normalize(glm::cross(to_c, glm::dvec3(0, 1, 0)));
    const glm::dvec3 b = glm::cross(to_c, a);
    const double rho = radius * max_impact * std::sqrt(u(rng)), ang = 2 * kPi * u(rng);
    const glm::dvec3 target = centre + rho * (std::cos(ang) * a + std::sin(ang) * b);
    rays.push_back({origin, glm::normalize(target - origin)});
  }
  return rays;
}

TEST(SolidRefraction, GlassSphereMatchesClosedForm) {
  const glm::dvec3 c(0.3, -0.2, 0.1);
  const double radius = 0.8;
  const auto glass = analytic_glass({sphere_at(c, radius)});
  for (double index : {1.1, 1.5, 2.4}) {
    double worst_point = 0, worst_dir = 0;
    for (const Ray& ray : rays_at_sphere(c, radius, 0.999, 2000, 7)) {
      const RefractedPath path = trace_solid_refraction(*glass, {}, ray, {index, 4, 16});
      ASSERT_EQ(path.end, PathEnd::kEscaped);
      ASSERT_EQ(path.entries, 1);
      ASSERT_EQ(path.bounces, 0);  // a sphere entered from outside never reflects totally
      const SphereExit e = closed_form_exit(c, radius, index, path.entry_point, ray.direction);
      worst_point = std::max(worst_point, glm::distance(path.exit_point, e.point));
      worst_dir = std::max(worst_dir, glm::distance(path.exit_direction, e.direction));
      worst_dir = std::max(worst_dir, glm::distance(path.exit_normal, (e.point - c) / radius));
    }
    EXPECT_LT(worst_point, 1e-9) << "index " << index;
    EXPECT_LT(worst_dir, 1e-9) << "index " << index;
  }
}

TEST(SolidRefraction, TessellatedSphereThroughEmbreeNearClosedForm) {
  // Embree on a 512 x 256 sphere: the faceted normals bend the rays a little off the closed form.
  const double radius = 1.0;
  const auto glass = mesh_glass(make_sphere(radius, 512, 256));
  std::vector<double> errors;
  for (const Ray& ray : rays_at_sphere(glm::dvec3(0.0), radius, 0.95, 2000, 11)) {
    const RefractedPath path = trace_solid_refraction(*glass, {}, ray, {1.5, 4, 16});
    ASSERT_EQ(path.end, PathEnd::kEscaped);
    ASSERT_EQ(path.entries, 1);
    const SphereExit e =
        closed_form_exit(glm::dvec3(0.0), radius, 1.5, path.entry_point, ray.direction);
    errors.push_back(glm::distance(path.exit_point, e.point));
  }
  std::sort(errors.begin(), errors.end());
  // A facet spans 2 pi / 512 radians: its normal is up to about 0.006 rad off the sphere's.
  EXPECT_LT(errors[errors.size() / 2], 0.01 * radius);
  EXPECT_LT(errors[errors.size() * 99 / 100], 0.05 * radius);
}

// Index 1: the path is the straight ray, and meets the object where the straight ray does.
TEST(SolidRefraction, IndexOneIsTheStraightPath) {
  Scene scene;
  scene.objects.push_back({"object", make_sphere(1.0, 64, 32)});
  const EmbreeTracer object(scene);
  const ObjectTrace trace = [&](const Ray& r) { return object.trace(r); };
  TriangleMesh torus = make_torus(0.9, 0.35, 96, 32);
  torus.transform(make_transform({0, 0, 2.2}, {1, 0, 0}, 60.0, 1.0));
  std::vector<std::unique_ptr<GlassSurface>> glasses;
  glasses.push_back(analytic_glass({sphere_at({0, 0, 2.2}, 0.8)}));
  TriangleMesh sphere = make_sphere(0.8, 64, 32);
  sphere.transform(make_transform({0, 0, 2.2}, {1, 0, 0}, 0.0, 1.0));
  glasses.push_back(mesh_glass(sphere));
  glasses.push_back(mesh_glass(torus));
  size_t met = 0;
  for (size_t g = 0; g < glasses.size(); ++g) {
    for (const Ray& ray : rays_at_sphere({0, 0, 2.2}, 0.8, 1.0, 1500, 3)) {
      const RefractedPath path = trace_solid_refraction(*glasses[g], trace, ray, {1.0, 4, 16});
      const Hit straight = object.trace(ray);
      ASSERT_NE(path.end, PathEnd::kLost);
      ASSERT_EQ(path.bounces, 0);
      EXPECT_LT(glm::distance(path.exit_direction, ray.direction), 1e-12);
      const glm::dvec3 on_line = path.exit_point - ray.origin;
      EXPECT_LT(glm::length(on_line - glm::dot(on_line, ray.direction) * ray.direction), 1e-6);
      ASSERT_EQ(path.end == PathEnd::kHitObject, straight.hit()) << "glass " << g;
      if (!straight.hit()) continue;
      ++met;
      // Embree intersects in float: the same line traced from another origin on it meets the
      // object a few float roundings of the distance away.
      const glm::dvec3 p = path.exit_point + path.object_hit.t * path.exit_direction;
      const double float_rounding =
          8.0 * std::numeric_limits<float>::epsilon() * (glm::length(ray.origin) + straight.t);
      EXPECT_LT(glm::distance(p, ray.origin + straight.t * ray.direction), float_rounding);
    }
  }
  EXPECT_GT(met, 2000u);  // the object lies behind the glass for most rays
}

TEST(SolidRefraction, RayThroughTheCentreGoesStraight) {
  const auto glass = analytic_glass({sphere_at({0, 0, 0}, 1.0)});
  for (double index : {1.0, 1.5, 2.4}) {
    const RefractedPath path =
        trace_solid_refraction(*glass, {}, Ray{{0, 0, 5}, {0, 0, -1}}, {index, 4, 16});
    EXPECT_EQ(path.end, PathEnd::kEscaped);
    EXPECT_LT(glm::distance(path.entry_point, glm::dvec3(0, 0, 1)), 1e-12);
    EXPECT_LT(glm::distance(path.exit_point, glm::dvec3(0, 0, -1)), 1e-12);
    EXPECT_LT(glm::distance(path.exit_direction, glm::dvec3(0, 0, -1)), 1e-12);
  }
}

TEST(SolidRefraction, GrazingEntryEndsWithAReason) {
  const auto analytic = analytic_glass({sphere_at({0, 0, 0}, 1.0)});
  const auto mesh = mesh_glass(make_sphere(1.0, 128, 64));
  for (const GlassSurface* glass : {analytic.get(), mesh.get()})
    for (double index : {1.0, 1.0 + 1e-9, 1.5, 2.4})
      for (double impact : {1.0 - 1e-3, 1.0 - 1e-7, 1.0 - 1e-12, 1.0, 1.0 + 1e-12}) {
        const RefractedPath path =
            trace_solid_refraction(*glass, {}, Ray{{impact, 0, 5}, {0, 0, -1}}, {index, 4, 16});
        EXPECT_TRUE(path.end == PathEnd::kEscaped || path.end == PathEnd::kBounceLimit)
            << path_end_name(path.end) << " index " << index << " impact " << impact;
        EXPECT_TRUE(finite(path.exit_point) && finite(path.exit_direction));
        EXPECT_NEAR(glm::length(path.exit_direction), 1.0, 1e-12);
      }
}

// A cube of glass, index 1.2: a ray entering the top face meets a side face at 90 degrees less
// its refracted angle r; the side reflects totally when cos r > 1 / 1.2.
TEST(SolidRefraction, CriticalAngleAtASideFace) {
  const auto glass = analytic_glass({box({1, 1, 1})});
  const double index = 1.2;
  const double sin_r_critical = std::sqrt(1.0 - 1.0 / (index * index));
  const auto path_at = [&](double sin_r) {
    const double sin_i = index * sin_r;
    const glm::dvec3 d(sin_i, 0, -std::sqrt(1 - sin_i * sin_i));
    // Enter the top face at x = 0.5: the side x = 1 is met before the bottom.
    return trace_solid_refraction(*glass, {}, Ray{glm::dvec3(0.5, 0, 1) - 3.0 * d, d},
                                  {index, 4, 16});
  };
  const RefractedPath below = path_at(sin_r_critical * (1 + 1e-6));  // r above critical at the side
  EXPECT_EQ(below.bounces, 0);                                       // leaves through the side
  EXPECT_NEAR(below.exit_point.x, 1.0, 1e-12);
  const RefractedPath above = path_at(sin_r_critical * (1 - 1e-6));
  EXPECT_EQ(above.bounces, 1);  // reflects at the side, leaves through the bottom
  EXPECT_NEAR(above.exit_point.z, -1.0, 1e-12);
  for (double rel : {-1e-15, 0.0, 1e-15}) {
    const RefractedPath at = path_at(sin_r_critical * (1 + rel));
    EXPECT_EQ(at.end, PathEnd::kEscaped);
    EXPECT_LE(at.bounces, 1);
    EXPECT_TRUE(finite(at.exit_point) && finite(at.exit_direction));
    EXPECT_NEAR(glm::length(at.exit_direction), 1.0, 1e-12);
  }
}

// A tall glass rod is a light pipe: an oblique ray entering its top reflects off the sides
// until the bounce limit ends it.
TEST(SolidRefraction, TotalInternalReflectionStopsAtTheBounceLimit) {
  const auto glass = analytic_glass({box({0.05, 0.05, 2.0})});
  const glm::dvec3 d = glm::normalize(glm::dvec3(0.6, 0.2, -1.0));
  const Ray ray{glm::dvec3(0.01, 0.0, 2.0) - 3.0 * d, d};
  for (int limit : {0, 1, 4, 9}) {
    const RefractedPath path = trace_solid_refraction(*glass, {}, ray, {1.5, limit, 16});
    EXPECT_EQ(path.end, PathEnd::kBounceLimit) << limit;
    EXPECT_TRUE(path.tir);
    EXPECT_EQ(path.bounces, limit + 1);
    EXPECT_TRUE(finite(path.exit_point) && finite(path.exit_direction));
  }
  // With room for every bounce the pipe lets the ray out of its bottom.
  const RefractedPath out = trace_solid_refraction(*glass, {}, ray, {1.5, 1000, 16});
  EXPECT_EQ(out.end, PathEnd::kEscaped);
  EXPECT_FALSE(out.tir);
  EXPECT_GT(out.bounces, 9);
  EXPECT_NEAR(out.exit_point.z, -2.0, 1e-9);
}

// Random rays at a glass torus (which they may enter twice) and a closed mesh torus: every path
// ends with one of the stated reasons, finite, none lost.
TEST(SolidRefraction, TorusPathsAllEndWithAReason) {
  AnalyticPrimitive analytic;
  analytic.kind = AnalyticPrimitive::Kind::kTorus;
  analytic.size = glm::dvec3(0.9, 0.35, 0);
  // Seen nearly edge-on, so rays cross both sides of the tube.
  analytic.to_world = glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(1, 0, 0));
  std::vector<std::unique_ptr<GlassSurface>> glasses;
  glasses.push_back(analytic_glass({analytic}));
  glasses.push_back(mesh_glass(tessellate(analytic, 48)));
  for (size_t g = 0; g < glasses.size(); ++g)
    for (double index : {1.1, 1.5, 2.4}) {
      int reentered = 0, bounced = 0;
      for (const Ray& ray : rays_at_sphere(glm::dvec3(0.0), 1.25, 1.0, 1500, 5)) {
        const RefractedPath path = trace_solid_refraction(*glasses[g], {}, ray, {index, 4, 16});
        ASSERT_NE(path.end, PathEnd::kLost) << "glass " << g << " index " << index;
        ASSERT_NE(path.end, PathEnd::kEntryLimit);
        ASSERT_TRUE(finite(path.exit_point) && finite(path.exit_direction));
        ASSERT_EQ(path.tir, path.end == PathEnd::kBounceLimit);
        reentered += path.entries > 1;
        bounced += path.bounces > 0;
      }
      EXPECT_GT(reentered, 0) << "glass " << g << " index " << index;
      EXPECT_GT(bounced, 0) << "glass " << g << " index " << index;
    }
}

TEST(SolidRefraction, RefusesBadInput) {
  const auto glass = analytic_glass({sphere_at({0, 0, 0}, 1.0)});
  EXPECT_THROW(trace_solid_refraction(*glass, {}, Ray{{0, 0, 5}, {0, 0, 0}}, {}), Error);
  EXPECT_THROW(trace_solid_refraction(*glass, {}, Ray{{NAN, 0, 5}, {0, 0, -1}}, {}), Error);
  EXPECT_THROW(trace_solid_refraction(*glass, {}, Ray{{0, 0, 5}, {0, 0, -1}}, {0.0, 4, 16}), Error);
}

}  // namespace
}  // namespace occam
