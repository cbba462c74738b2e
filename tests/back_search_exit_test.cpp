// The image-space exits (refract/back_search_exit.h, refract/wyman05_exit.h) on a glass sphere
// against the closed form.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "refract/back_search_exit.h"
#include "refract/wyman05_exit.h"
#include "support/glass_sphere.h"

namespace occam {
namespace {

using testing::closed_form_exit;
using testing::sphere_at;

// One back-face map texel's footprint at `point`.
double texel_tolerance(const GlassFaceMap& map, const glm::dvec3& point) {
  const auto ip = map.camera_d().project(point);
  const auto a = map.camera_d().unproject(ip->pixel, ip->depth);
  const auto b = map.camera_d().unproject(ip->pixel + glm::dvec2(1, 0), ip->depth);
  return glm::distance(*a, *b);
}
using testing::SphereExit;

// A glass sphere seen from beyond it, its back-face map at 256 texels, a 64-pixel eye.
struct GlassSphereScene {
  glm::dvec3 c{2.2, 0, 0};
  double radius = 0.8;
  std::unique_ptr<GlassSurface> glass = analytic_glass({sphere_at(c, radius)});
  Eye eye = [this] {
    Eye e;
    e.position = {5.0, 0.35, 0.25};
    e.look_at = c;
    e.fov_y_deg = 20.0;
    return e;
  }();
  int resolution = 64;
  std::unique_ptr<GlassFaceMap> map =
      capture_glass_faces(*glass, {c, radius}, eye.position, 256, kBackFaces);
  std::unique_ptr<Camera<double>> camera = eye_camera(eye, resolution);
};

// The back-face map searched along the refracted ray (refract/back_search_exit.h): on a glass
// sphere its exit points lie within one texel footprint of the closed form for 99% of rays, and
// at index 1 its rays stay on the eye rays.
TEST(BackSearchExit, GlassSphereExitsWithinATexelOfTheClosedForm) {
  const GlassSphereScene g;
  for (double index : {1.0, 1.1, 1.5, 2.4}) {
    const ExitRays exits = back_search_exit_rays(*g.glass, *g.map, g.eye, g.resolution, index);
    EXPECT_TRUE(exits.tir_pixels.empty());  // a sphere never reflects totally
    ASSERT_GT(exits.rays.rays.size(), 2000u);
    size_t within = 0;
    for (size_t i = 0; i < exits.rays.rays.size(); ++i) {
      const uint32_t px = exits.rays.pixel[i];
      const Ray eye_ray = eye_pixel_ray(*g.camera, px);
      const RefractedPath exact = trace_solid_refraction(*g.glass, {}, eye_ray, {index, 4, 16});
      const SphereExit e =
          closed_form_exit(g.c, g.radius, index, exact.entry_point, eye_ray.direction);
      const glm::dvec3 found = exits.rays.surface_point[i];
      const auto ip = g.map->camera_d().project(e.point);
      ASSERT_TRUE(ip.has_value());
      const auto a = g.map->camera_d().unproject(ip->pixel, ip->depth);
      const auto b = g.map->camera_d().unproject(ip->pixel + glm::dvec2(1, 0), ip->depth);
      within += glm::distance(found, e.point) <= glm::distance(*a, *b);
      if (index == 1.0) {  // the straight path: on the eye ray's line, along its direction
        const glm::dvec3 v = exits.rays.rays[i].origin - eye_ray.origin;
        EXPECT_LT(glm::length(v - glm::dot(v, eye_ray.direction) * eye_ray.direction), 1e-6);
        EXPECT_LT(glm::distance(exits.rays.rays[i].direction, eye_ray.direction), 1e-12);
      }
    }
    EXPECT_GE(double(within), 0.99 * double(exits.rays.rays.size())) << "index " << index;
  }
}

// Wyman's blend on a sphere: exact for the ray through the centre (d_V = d_N = the diameter),
// its exit error growing with the angle of incidence; every glass pixel the back search lets out
// gets a ray or a (false) TIR from it, none lost, none NaN.
TEST(Wyman05Exit, GlassSphereErrorGrowsWithIncidence) {
  const GlassSphereScene g;
  for (double index : {1.1, 1.5, 2.4}) {
    const ExitRays exits = wyman05_exit_rays(*g.glass, *g.map, g.eye, g.resolution, index);
    const ExitRays searched = back_search_exit_rays(*g.glass, *g.map, g.eye, g.resolution, index);
    EXPECT_GE(exits.rays.rays.size() + exits.tir_pixels.size(),
              searched.rays.rays.size() * 99 / 100);
    std::vector<double> central, outer;  // impact parameter below 0.3 and above 0.7 radii
    for (size_t i = 0; i < exits.rays.rays.size(); ++i) {
      const Ray eye_ray = eye_pixel_ray(*g.camera, exits.rays.pixel[i]);
      const RefractedPath exact = trace_solid_refraction(*g.glass, {}, eye_ray, {index, 4, 16});
      const SphereExit e =
          closed_form_exit(g.c, g.radius, index, exact.entry_point, eye_ray.direction);
      const double error = glm::distance(glm::dvec3(exits.rays.surface_point[i]), e.point);
      ASSERT_TRUE(std::isfinite(error));
      const glm::dvec3 v = g.c - eye_ray.origin;
      const double impact =
          glm::length(v - glm::dot(v, eye_ray.direction) * eye_ray.direction) / g.radius;
      if (impact < 0.3) central.push_back(error);
      if (impact > 0.7) outer.push_back(error);
    }
    ASSERT_GT(central.size(), 50u);
    ASSERT_GT(outer.size(), 50u);
    std::sort(central.begin(), central.end());
    std::sort(outer.begin(), outer.end());
    EXPECT_LT(central[central.size() / 2], outer[outer.size() / 2]) << "index " << index;
  }
  // The ray through the centre: d_V = d_N, the exit is the antipode.
  Eye centred = g.eye;
  centred.look_at = g.c;
  const ExitRays one = wyman05_exit_rays(*g.glass, *g.map, centred, 1, 1.5);
  ASSERT_EQ(one.rays.rays.size(), 1u);
  EXPECT_LT(glm::distance(glm::dvec3(one.rays.surface_point[0]),
                          g.c + g.radius * glm::normalize(g.c - g.eye.position)),
            texel_tolerance(*g.map, g.c - g.radius * glm::normalize(g.eye.position - g.c)));
}

}  // namespace
}  // namespace occam
