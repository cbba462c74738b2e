// Camera::world_to_camera and world_to_ndc, the matrices an EXR's worldToCamera and worldToNDC
// hold (docs/store.md), on every camera of the contract: the matrix gives project()'s pixel
// after the divide by w, and camera space is the frame with x right, y up and z forward.
#include <cmath>

#include <gtest/gtest.h>

#include "support/contract_cases.h"

namespace occam {
namespace {

using namespace testing;

constexpr double kRelative = 1e-9;  // pixel error over the image size, as the contract's bound

class StandardView : public ::testing::TestWithParam<ContractCase> {
 protected:
  void SetUp() override { cam = make_camera<double>(GetParam().entry, test_params(GetParam())); }
  std::unique_ptr<Camera<double>> cam;
};

glm::dvec3 divided(const glm::dmat4& m, const glm::dvec3& x) {
  const glm::dvec4 h = m * glm::dvec4(x, 1.0);
  return glm::dvec3(h) / h.w;
}

// The matrix is project() over the image size, the depth range's ends z = 0 and z = 1.
void expect_ndc_is_projection(const Camera<double>& camera, const glm::dmat4& to_ndc) {
  const Camera<double>* cam = &camera;
  const glm::dvec2 size(cam->width(), cam->height());
  double worst = 0;
  size_t checked = 0;
  for (const Sample& s : samples(*cam, 2000, 7)) {
    const auto x = cam->unproject(s.pixel, s.depth);
    if (!x) continue;
    const auto p = cam->project(*x);
    ASSERT_TRUE(p);
    const glm::dvec3 ndc = divided(to_ndc, *x);
    worst =
        std::max(worst, glm::length(glm::dvec2(ndc) * size - p->pixel) / std::max(size.x, size.y));
    EXPECT_GE(ndc.z, -1e-12);
    EXPECT_LE(ndc.z, 1.0 + 1e-12);
    ++checked;
  }
  EXPECT_GT(checked, 1000u);
  EXPECT_LT(worst, kRelative);
  // The depth range's ends are NDC's z = 0 and z = 1.
  const glm::dvec2 centre = 0.5 * size;
  EXPECT_NEAR(divided(to_ndc, *cam->unproject(centre, cam->near_depth())).z, 0.0, 1e-9);
  EXPECT_NEAR(divided(to_ndc, *cam->unproject(centre, cam->far_depth())).z, 1.0, 1e-9);
}

// A camera of straight rays that is one projective piece (world lines image to lines, along
// which 1/w is affine, in one capture pass) is one projective map: the pinhole, the orthographic
// camera. It must give that matrix; any camera that gives one is held to it.
bool is_one_projective_map(const Camera<double>& camera) {
  const CameraCaps caps = camera.caps();
  return caps.linear_rays && caps.perspective_dda && camera.capture_passes() == 1;
}

TEST_P(StandardView, WorldToNdcIsTheProjection) {
  const std::string name(GetParam().entry.name);
  const std::optional<glm::dmat4> to_ndc = cam->world_to_ndc();
  if (is_one_projective_map(*cam)) {
    ASSERT_TRUE(to_ndc) << name << " is one projective map, yet gives no world_to_ndc";
  }
  if (!to_ndc) GTEST_SKIP() << name << " has no linear projection";
  expect_ndc_is_projection(*cam, *to_ndc);
}

// A pinhole whose focal lengths differ and whose principal point is off the centre.
TEST(StandardViewPinhole, WorldToNdcHoldsEveryIntrinsic) {
  ParamSet p(SourceLocation{"test"});
  p.set("position", glm::dvec3(1.5, -0.5, 4.0));
  p.set("up", glm::dvec3(0.2, 1.0, 0.1));
  p.set("width", int64_t(200));
  p.set("height", int64_t(120));
  p.set("fx", 310.0);
  p.set("fy", 270.0);
  p.set("cx", 87.25);
  p.set("cy", 70.5);
  p.set("near", 0.25);
  p.set("far", 40.0);
  const auto cam = make_camera<double>("pinhole", p);
  const std::optional<glm::dmat4> to_ndc = cam->world_to_ndc();
  ASSERT_TRUE(to_ndc);
  expect_ndc_is_projection(*cam, *to_ndc);
}

// Camera space is rigid and left-handed, and against the projection x is right, y up and z
// forward (the depth itself where the depth is z).
TEST_P(StandardView, WorldToCameraIsTheFrameWithYUp) {
  const std::optional<glm::dmat4> to_camera = cam->world_to_camera();
  if (!to_camera) GTEST_SKIP() << GetParam().entry.name << " has no frame";
  const glm::dmat3 r(*to_camera);
  const glm::dmat3 should_be_identity = glm::transpose(r) * r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(should_be_identity[i][j], i == j ? 1.0 : 0.0, 1e-12);
  EXPECT_NEAR(glm::determinant(r), -1.0, 1e-12);
  EXPECT_EQ((*to_camera)[0][3], 0.0);
  EXPECT_EQ((*to_camera)[3][3], 1.0);
  const std::optional<glm::dmat4> to_ndc = cam->world_to_ndc();
  if (!to_ndc) return;
  const glm::dmat4 camera_to_ndc = *to_ndc * glm::inverse(*to_camera);
  const double d = 0.5 * (cam->near_depth() + std::min(cam->far_depth(), 10.0));
  const glm::dvec3 on_axis = divided(camera_to_ndc, {0, 0, d});
  EXPECT_GT(divided(camera_to_ndc, {0.01, 0, d}).x, on_axis.x);     // right
  EXPECT_LT(divided(camera_to_ndc, {0, 0.01, d}).y, on_axis.y);     // up: NDC's y runs down
  EXPECT_GT(divided(camera_to_ndc, {0, 0, 1.1 * d}).z, on_axis.z);  // forward: deeper
  if (!cam->caps().depth_is_w) return;
  for (const Sample& s : samples(*cam, 200, 8)) {
    if (const auto x = cam->unproject(s.pixel, s.depth)) {
      EXPECT_NEAR(divided(*to_camera, *x).z, s.depth, 1e-9 * s.depth);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registry, StandardView, ::testing::ValuesIn(contract_cases()), param_name);

}  // namespace
}  // namespace occam
