// The tir_k exit (refract/tir_k_exit.h): on a glass sphere its exits lie within a texel of the
// closed form; in a glass cube, where most paths reflect totally off the side faces, it takes as
// many internal reflections as the exact path on nearly every pixel, and the one-interface
// back search does not.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "reflect/reflector_setup.h"
#include "refract/back_search_exit.h"
#include "refract/tir_k_exit.h"
#include "scene/procedural.h"
#include "support/glass_sphere.h"

namespace occam {
namespace {

using testing::closed_form_exit;
using testing::sphere_at;
using testing::SphereExit;

Eye eye_at(const glm::dvec3& position, const glm::dvec3& look_at, double fov_y_deg) {
  Eye e;
  e.position = position;
  e.look_at = look_at;
  e.fov_y_deg = fov_y_deg;
  return e;
}

// One face-map texel's footprint at `point`.
double texel_footprint(const GlassFaceMap& map, const glm::dvec3& point) {
  const auto ip = map.camera_d().project(point);
  const auto a = map.camera_d().unproject(ip->pixel, ip->depth);
  const auto b = map.camera_d().unproject(ip->pixel + glm::dvec2(1, 0), ip->depth);
  return glm::distance(*a, *b);
}

// The first `count` crossings' maps.
struct GlassMaps {
  std::vector<std::unique_ptr<GlassFaceMap>> owned;
  std::vector<const GlassFaceMap*> layers;
  const GlassFaceMap& back() const { return *layers[1]; }
};
GlassMaps capture_maps(const GlassSurface& glass, const BoundingSphere& bounds, const Eye& eye,
                       int resolution, int count = 2) {
  GlassMaps maps;
  for (int layer = 0; layer < count; ++layer) {
    maps.owned.push_back(capture_glass_faces(glass, bounds, eye.position, resolution, layer));
    maps.layers.push_back(maps.owned.back().get());
  }
  return maps;
}

TEST(TirKExit, GlassSphereExitsWithinATexelOfTheClosedForm) {
  const glm::dvec3 c{2.2, 0, 0};
  const double radius = 0.8;
  const auto glass = analytic_glass({sphere_at(c, radius)});
  const Eye eye = eye_at({5.0, 0.35, 0.25}, c, 20.0);
  const GlassMaps maps = capture_maps(*glass, {c, radius}, eye, 256);
  const auto camera = eye_camera(eye, 64);
  for (double index : {1.1, 1.5, 2.4}) {
    const ExitRays exits = tir_k_exit_rays(*glass, maps.layers, eye, 64, index, 4);
    EXPECT_TRUE(exits.tir_pixels.empty());  // a sphere never reflects totally
    ASSERT_GT(exits.rays.rays.size(), 2000u);
    size_t within = 0;
    for (size_t i = 0; i < exits.rays.rays.size(); ++i) {
      EXPECT_EQ(exits.bounces[i], 0u);
      const Ray eye_ray = eye_pixel_ray(*camera, exits.rays.pixel[i]);
      const RefractedPath exact = trace_solid_refraction(*glass, {}, eye_ray, {index, 4, 16});
      const SphereExit e = closed_form_exit(c, radius, index, exact.entry_point, eye_ray.direction);
      within += glm::distance(glm::dvec3(exits.rays.surface_point[i]), e.point) <=
                texel_footprint(maps.back(), e.point);
    }
    EXPECT_GE(double(within), 0.99 * double(exits.rays.rays.size())) << "index " << index;
  }
}

// A glass cube seen across a corner: rays that enter the faces the eye sees meet a side face
// beyond the critical angle and reflect, some more than once.
struct GlassCube {
  TriangleMesh mesh = [] {
    TriangleMesh m = make_box(glm::dvec3(0.6), 4);
    m.transform(glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(2.2, 0, 0)), 0.5,
                            glm::normalize(glm::dvec3(1, 1, 0))));
    return m;
  }();
  std::unique_ptr<GlassSurface> glass = mesh_glass(mesh);
  BoundingSphere bounds = mesh.bounding_sphere();
  Eye eye = eye_at({5.0, 1.4, 1.1}, bounds.center, 24.0);
};

TEST(TirKExit, GlassCubeTakesTheExactPathsInternalReflections) {
  const GlassCube cube;
  const int resolution = 64, k = 4;
  const GlassMaps maps = capture_maps(*cube.glass, cube.bounds, cube.eye, 512);
  for (double index : {1.5, 2.4}) {
    SolidRefractionParams params;
    params.index = index;
    params.max_bounces = k;
    Reflector as_reflector;
    as_reflector.shape = ReflectorShape::kMesh;
    as_reflector.mesh = cube.mesh;
    const RefractionPaths exact =
        trace_refraction_paths(as_reflector, cube.eye, resolution, params, {});
    size_t bouncing = 0;
    for (const RefractedPath& p : exact.paths) bouncing += p.first_stay_bounces > 0;
    const auto agreement = [&](const ExitRays& method) {
      return compare_exits(method, std::vector<Hit>(method.rays.rays.size()), exact);
    };
    const ExitAgreement tir_k =
        agreement(tir_k_exit_rays(*cube.glass, maps.layers, cube.eye, resolution, index, k));
    const ExitAgreement one =
        agreement(back_search_exit_rays(*cube.glass, maps.back(), cube.eye, resolution, index));
    ASSERT_GT(tir_k.bounce_compared, 1000u) << "index " << index;
    // The scene is a test of reflections only if many paths take some.
    EXPECT_GT(double(bouncing), 0.2 * double(tir_k.bounce_compared)) << "index " << index;
    EXPECT_GE(double(tir_k.bounce_agree), 0.95 * double(tir_k.bounce_compared))
        << "index " << index;
    EXPECT_LT(one.bounce_agree + bouncing / 2, tir_k.bounce_agree) << "index " << index;
  }
}

// A glass torus seen nearly edge on: reflected rays run into the far side of the tube, a span
// one pair of face maps does not hold. Two pairs hold it, and tir_k then takes the exact
// reflections on nearly every pixel.
TEST(TirKExit, ASecondPairOfMapsHoldsTheTorusFarSide) {
  const Reflector torus = make_reflector("torus", {2.2, 0, 0}, 0.8);
  const auto glass = glass_of(torus);
  const BoundingSphere bounds = glass_bounds(torus);
  const Eye eye = eye_at(default_refraction_eye(), torus.center, 20.0);
  const int resolution = 64;
  SolidRefractionParams params;
  params.index = 1.5;
  const RefractionPaths exact = trace_refraction_paths(torus, eye, resolution, params, {});
  const GlassMaps maps = capture_maps(*glass, bounds, eye, 256, 4);
  const auto agreement = [&](size_t layers) {
    const ExitRays rays = tir_k_exit_rays(*glass, std::span(maps.layers).first(layers), eye,
                                          resolution, params.index, 4);
    return compare_exits(rays, std::vector<Hit>(rays.rays.rays.size()), exact);
  };
  const ExitAgreement one = agreement(2), two = agreement(4);
  ASSERT_GT(two.bounce_compared, 1000u);
  EXPECT_GE(double(two.bounce_agree), 0.95 * double(two.bounce_compared));  // 96% measured
  EXPECT_GT(two.bounce_agree, one.bounce_agree + one.bounce_compared / 50);
  EXPECT_LT(two.no_ray, one.no_ray);
  EXPECT_THROW(tir_k_exit_rays(*glass, std::span(maps.layers).first(3), eye, 8, 1.5, 4), Error);
}

// With no reflection followed, a path that reflects totally ends there, stated as TIR; with
// k = 1 those that would reflect twice end.
TEST(TirKExit, TheBounceLimitEndsPathsAsTir) {
  const GlassCube cube;
  const GlassMaps maps = capture_maps(*cube.glass, cube.bounds, cube.eye, 256);
  const ExitRays none = tir_k_exit_rays(*cube.glass, maps.layers, cube.eye, 48, 1.5, 0);
  const ExitRays one = tir_k_exit_rays(*cube.glass, maps.layers, cube.eye, 48, 1.5, 1);
  EXPECT_GT(none.tir_pixels.size(), 100u);
  EXPECT_LT(one.tir_pixels.size(), none.tir_pixels.size());
  for (uint16_t b : none.bounces) EXPECT_EQ(b, 0u);
  for (uint16_t b : one.bounces) EXPECT_LE(b, 1u);
  for (const Ray& r : one.rays.rays) {
    ASSERT_TRUE(std::isfinite(r.origin.x + r.origin.y + r.origin.z));
    ASSERT_NEAR(glm::length(r.direction), 1.0, 1e-9);
  }
}

}  // namespace
}  // namespace occam
