// The camera contract's GLSL twin: camera_contract.comp.<camera> runs cam_project,
// cam_unproject and cam_ray_speed over the contract's cases on Vulkan, held to the C++ double
// reference with stated bounds.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "support/camera_kernel.h"
#include "support/contract_cases.h"
#include "support/gpu.h"
#include "support/report.h"
#include "vk/shader_library.h"

namespace occam {
namespace {

// The contract's cases and helpers (support/contract_cases.h).
using namespace testing;

// Bounds the twin is held to (the note on the camera-contract issue quotes them).
constexpr double kGpuPx = 5e-3;  // GLSL float against C++ double
constexpr double kGpuDepth = 2e-6;

// The GLSL twin: camera_contract.comp.<camera> runs cam_project, cam_unproject and cam_ray_speed
// over the same cases on Vulkan.
class CameraContractGpu : public testing::GpuTest,
                          public ::testing::WithParamInterface<ContractCase> {};

TEST_P(CameraContractGpu, ShaderAgreesWithCppDouble) {
  const CameraEntry& entry = GetParam().entry;
  const std::string kernel_name = "camera_contract.comp." + std::string(entry.name);
  ASSERT_TRUE(vk::spirv_exists(kernel_name)) << "add shaders/cameras/" << entry.name << ".glsl";
  const auto cam_d = make_camera<double>(entry, test_params(GetParam()));
  const auto cam_f = make_camera<float>(entry, test_params(GetParam()));

  std::vector<device::CameraCase> cases;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const Sample& s : samples(*cam_d, 2048, 7)) {
    const auto x = cam_d->unproject(s.pixel, s.depth);
    if (!x) continue;
    const glm::dvec3 dir(n(rng), n(rng), n(rng));
    cases.push_back({glm::vec4(glm::vec3(*x), 0),
                     glm::vec4(float(s.pixel.x), float(s.pixel.y), float(s.depth), 0),
                     glm::vec4(glm::vec3(dir), 0)});
  }
  // Domain edges: behind the camera and past far must come back empty on the GPU too.
  const glm::dvec2 probe = probe_pixel(*cam_d);
  const glm::vec2 probe_f(probe);
  const glm::dvec3 x0 = *cam_d->unproject(probe, cam_d->near_depth());
  const glm::dvec3 ahead = *cam_d->unproject(probe, cam_d->near_depth() + 1) - x0;
  cases.push_back({glm::vec4(glm::vec3(x0 - 3.0 * ahead), 0), glm::vec4(probe_f, -1, 0),
                   glm::vec4(1, 0, 0, 0)});
  cases.push_back({glm::vec4(glm::vec3(x0 + 5000.0 * ahead), 0), glm::vec4(probe_f, 5000, 0),
                   glm::vec4(1, 0, 0, 0)});

  const std::vector<device::CameraAnswer> answers =
      testing::run_camera_kernel(context(), *cam_f, cases);

  double worst_px = 0, worst_depth = 0, worst_point = 0, worst_speed = 0;
  size_t domain_disagreements = 0;
  for (size_t i = 0; i < cases.size(); ++i) {
    const device::CameraCase& c = cases[i];
    const device::CameraAnswer& a = answers[i];
    const auto p = cam_d->project(glm::dvec3(glm::vec3(c.world)));
    if (bool(p) != (a.projected.w == 1.0f)) {
      ++domain_disagreements;
      continue;
    }
    if (p) {
      worst_px = std::max(worst_px, glm::length(glm::dvec2(a.projected) - p->pixel));
      worst_depth = std::max(worst_depth, std::abs(a.projected.z - p->depth) / p->depth);
    }
    const auto x = cam_d->unproject(glm::dvec2(c.pixel_depth), c.pixel_depth.z);
    domain_disagreements += bool(x) != (a.unprojected.w == 1.0f);
    if (x && a.unprojected.w == 1.0f)
      worst_point = std::max(worst_point, glm::length(glm::dvec3(a.unprojected) - *x) /
                                              std::max(1.0, glm::length(*x)));
    const auto speed =
        cam_d->ray_speed(glm::dvec3(glm::vec3(c.world)), glm::dvec3(glm::vec3(c.direction)));
    domain_disagreements += bool(speed) != (a.speed.w == 1.0f);
    if (speed && a.speed.w == 1.0f)
      worst_speed = std::max(worst_speed, std::abs(a.speed.x - *speed) / std::max(1.0, *speed));
  }
  // The last two cases sit well outside the domain, so domain answers must agree exactly; the
  // random cases sit inside it.
  EXPECT_EQ(domain_disagreements, 0u);
  EXPECT_EQ(answers[cases.size() - 1].projected.w, 0.0f);
  EXPECT_EQ(answers[cases.size() - 2].projected.w, 0.0f);
  EXPECT_LT(worst_px, kGpuPx);
  EXPECT_LT(worst_depth, kGpuDepth);
  EXPECT_LT(worst_point, kGpuDepth);
  EXPECT_LT(worst_speed, 1e-4);
  RecordProperty("worst_px", testing::sci(worst_px));
  RecordProperty("worst_depth_relative", testing::sci(worst_depth));
  RecordProperty("worst_speed_relative", testing::sci(worst_speed));
}

INSTANTIATE_TEST_SUITE_P(Registry, CameraContractGpu, ::testing::ValuesIn(contract_cases()),
                         param_name);

}  // namespace
}  // namespace occam
