// The SPOC's GLSL twin at the edges of its domain, against the float C++ camera it mirrors.
#include <gtest/gtest.h>

#include "cameras/registry.h"
#include "support/camera_kernel.h"
#include "support/gpu.h"

namespace occam {
namespace {

class SpocGpu : public testing::GpuTest {};

TEST_F(SpocGpu, ProjectRejectsAPixelTheDistortionMadeNonFinite) {
  // A point just past near and far off the axis: its reference pixel is finite (about 1e20 px)
  // but its distance from the pole overflows float, so the radial scale rp / r is inf / inf and
  // the distorted pixel NaN. The C++ camera rejects it; the twin must too, not answer NaN.
  ParamSet p(SourceLocation{"spoc_gpu_test"});
  p.set("position", glm::dvec3(0, 0, 0));
  p.set("look_at", glm::dvec3(0, 0, -1));  // axis-aligned, so the view transform is exact
  p.set("near", 0.1);
  p.set("far", 100.0);
  p.set("pole", glm::dvec3(0, 0, -10));
  p.set("widen_fov", false);
  const auto camera = make_camera<float>("spoc", p);
  const glm::vec3 far_off(4.5e16f, 0.0f, -0.2f);
  ASSERT_FALSE(camera->project(far_off)) << "the case must exercise the C++ rejection";

  const std::vector<device::CameraCase> cases = {
      {glm::vec4(far_off, 0), glm::vec4(0, 0, 1, 0), glm::vec4(1, 0, 0, 0)},
      // A point the camera sees, so the kernel is shown to answer at all.
      {glm::vec4(0.1f, 0.2f, -5.0f, 0), glm::vec4(0, 0, 1, 0), glm::vec4(1, 0, 0, 0)}};
  ASSERT_TRUE(camera->project(glm::vec3(cases[1].world)));
  const auto answers = testing::run_camera_kernel(context(), *camera, cases);
  EXPECT_EQ(answers[0].projected.w, 0.0f)
      << "GLSL cam_project answered pixel (" << answers[0].projected.x << ", "
      << answers[0].projected.y << ")";
  EXPECT_EQ(answers[1].projected.w, 1.0f);
}

}  // namespace
}  // namespace occam
