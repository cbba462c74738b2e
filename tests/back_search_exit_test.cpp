// The back_search exit (reflect/back_search_exit.h) on a glass sphere against the closed form.
#include <gtest/gtest.h>

#include "reflect/back_search_exit.h"
#include "support/glass_sphere.h"

namespace occam {
namespace {

using testing::closed_form_exit;
using testing::sphere_at;
using testing::SphereExit;

// The back-face map searched along the refracted ray (reflect/back_search_exit.h): on a glass
// sphere its exit points lie within one texel footprint of the closed form for 99% of rays, and
// at index 1 its rays stay on the eye rays.
TEST(BackSearchExit, GlassSphereExitsWithinATexelOfTheClosedForm) {
  const glm::dvec3 c(2.2, 0, 0);
  const double radius = 0.8;
  const auto glass = analytic_glass({sphere_at(c, radius)});
  Eye eye;
  eye.position = {5.0, 0.35, 0.25};
  eye.look_at = c;
  eye.fov_y_deg = 20.0;
  const int resolution = 64;
  const auto map = capture_back_faces(*glass, {c, radius}, eye.position, 256);
  const auto camera = eye_camera(eye, resolution);
  for (double index : {1.0, 1.1, 1.5, 2.4}) {
    const ExitRays exits = back_search_exit_rays(*glass, *map, eye, resolution, index);
    EXPECT_TRUE(exits.tir_pixels.empty());  // a sphere never reflects totally
    ASSERT_GT(exits.rays.rays.size(), 2000u);
    size_t within = 0;
    for (size_t i = 0; i < exits.rays.rays.size(); ++i) {
      const uint32_t px = exits.rays.pixel[i];
      const Ray eye_ray = eye_pixel_ray(*camera, px);
      const RefractedPath exact = trace_solid_refraction(*glass, {}, eye_ray, {index, 4, 16});
      const SphereExit e = closed_form_exit(c, radius, index, exact.entry_point, eye_ray.direction);
      const glm::dvec3 found = exits.rays.surface_point[i];
      const auto ip = map->camera_d->project(e.point);
      ASSERT_TRUE(ip.has_value());
      const auto a = map->camera_d->unproject(ip->pixel, ip->depth);
      const auto b = map->camera_d->unproject(ip->pixel + glm::dvec2(1, 0), ip->depth);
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

}  // namespace
}  // namespace occam
