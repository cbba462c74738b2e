// The pinhole against GLM's own perspective projection.
#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <random>

#include "cameras/pinhole/pinhole.h"
#include "cameras/registry.h"

namespace occam {
namespace {

TEST(Pinhole, AgreesWithGlmPerspectiveAndProject) {
  const glm::dvec3 eye(1.0, 2.0, 6.0), target(0.2, -0.1, 0.0), up(0, 1, 0);
  const int w = 400, h = 300;
  const double fov = 50.0, znear = 0.1, zfar = 100.0;
  ParamSet p(SourceLocation{"test"});
  p.set("position", eye);
  p.set("look_at", target);
  p.set("up", up);
  p.set("fov_y_deg", fov);
  p.set("width", int64_t(w));
  p.set("height", int64_t(h));
  p.set("near", znear);
  p.set("far", zfar);
  const auto cam = make_camera<double>("pinhole", p);
  const glm::dmat4 view = glm::lookAt(eye, target, up);
  const glm::dmat4 proj = glm::perspective(glm::radians(fov), double(w) / h, znear, zfar);
  const glm::dvec4 viewport(0, 0, w, h);

  std::mt19937 rng(12111);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  // Every point of the cube lies between near and far, so every one must project.
  for (int i = 0; i < 1000; ++i) {
    const glm::dvec3 x(u(rng), u(rng), u(rng));
    const auto ours = cam->project(x);
    ASSERT_TRUE(ours) << "(" << x.x << ", " << x.y << ", " << x.z << ")";
    const glm::dvec3 win = glm::project(x, view, proj, viewport);
    // GLM's window y grows upward; ours grows downward.
    EXPECT_NEAR(ours->pixel.x, win.x, 1e-9 * w);
    EXPECT_NEAR(ours->pixel.y, h - win.y, 1e-9 * h);
    // Our depth is view-space z; GLM's view space looks down -z.
    EXPECT_NEAR(ours->depth, -(view * glm::dvec4(x, 1.0)).z, 1e-12 * ours->depth);
  }
}

TEST(Pinhole, IntrinsicsOverrideFieldOfView) {
  ParamSet p(SourceLocation{"test"});
  p.set("fx", 500.0);
  p.set("cx", 100.0);
  p.set("cy", 80.0);
  const auto cam = make_camera<double>("pinhole", p);
  const auto* pinhole = dynamic_cast<const PinholeCamera<double>*>(cam.get());
  ASSERT_NE(pinhole, nullptr);
  EXPECT_EQ(pinhole->fx(), 500.0);
  EXPECT_EQ(pinhole->fy(), 500.0);
  // The optical axis lands on the principal point.
  const auto axis = cam->project(pinhole->frame().eye + 3.0 * pinhole->frame().forward);
  ASSERT_TRUE(axis);
  EXPECT_NEAR(axis->pixel.x, 100.0, 1e-9);
  EXPECT_NEAR(axis->pixel.y, 80.0, 1e-9);
}

}  // namespace
}  // namespace occam
