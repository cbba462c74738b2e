// The CPU search compiled for a camera's class (intersect/kernel_search.h) against the same search
// through the camera contract: every registered camera and the test-only fisheye, at its defaults
// and its contract parameter sets, every method it supports, ray by ray and field by field.
#include <fmt/format.h>
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "cameras/registry.h"
#include "intersect/cpu_intersect.h"
#include "jobs/compare_job.h"
#include "support/impostor_fixture.h"
#include "support/ray_outcomes.h"
#include "support/registered_camera.h"
#include "support/test_cameras.h"

namespace occam {
namespace {

using testing::Fixture;

TEST(KernelSearch, EveryCameraClassHasOne) {
  for (const CameraEntry& e : testing::suite_cameras())
    EXPECT_NE(e.search_rays, nullptr) << e.name << " exposes no math(): its CPU search would "
                                      << "call it through the contract";
}

// The fisheye registered below is gone again after a test that registered it fails an ASSERT.
TEST(KernelSearch, AFailedTestLeavesTheFisheyeUnregistered) {
  EXPECT_FATAL_FAILURE(
      {
        const testing::RegisteredCamera fisheye(camera_entry<FisheyeCamera>());
        ASSERT_EQ(find_camera("fisheye").name, "a failed assertion");
      },
      "a failed assertion");
  EXPECT_THROW(find_camera("fisheye"), Error);
}

TEST(KernelSearch, AnswersAsTheContractDoes) {
  const testing::RegisteredCamera fisheye(camera_entry<FisheyeCamera>());
  CompareJob job;
  const Scene scene = compare_scene(job);
  const SecondaryRays rays =
      make_secondary_rays(job.reflector, scene.eye, 64, SecondaryKind::kReflect);
  size_t compared = 0, hits = 0;
  for (const CameraEntry& e : testing::suite_cameras()) {
    std::vector<NamedParams> sets = {{"defaults", {}}};
    if (e.contract_parameter_sets)
      for (NamedParams& s : e.contract_parameter_sets()) sets.push_back(std::move(s));
    for (const NamedParams& set : sets) {
      Fixture f(scene.objects[0].mesh, job.reflector.center, 128, std::string(e.name), set.params);
      const ImpostorTarget target = f.impostor.target();
      for (Method m : kAllMethods) {
        if (answers_from_cube(m) || !method_supports(m, target.camera.caps())) continue;
        std::vector<RayOutcome> kernel(rays.rays.size()), contract(rays.rays.size());
        ASSERT_TRUE(e.search_rays(m, target, {}, rays.rays, kernel)) << e.name;
        intersect_cpu_through_contract(m, target, {}, rays.rays, contract);
        for (size_t i = 0; i < kernel.size(); ++i) {
          ASSERT_EQ(kernel[i], contract[i])
              << fmt::format("{} {} {} ray {}", e.name, set.name, method_name(m), i);
          hits += kernel[i].hit();
        }
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 20u);  // cameras x parameter sets x methods
  EXPECT_GT(hits, 10000u);   // the rays meet the impostors
}

TEST(KernelSearch, RefusesATargetOfAnotherClass) {
  CompareJob job;
  const Scene scene = compare_scene(job);
  Fixture f(scene.objects[0].mesh, job.reflector.center, 32, "spoc");
  const std::vector<Ray> rays(4);
  std::vector<RayOutcome> out(rays.size());
  EXPECT_FALSE(
      find_camera("pinhole").search_rays(Method::kCurve, f.impostor.target(), {}, rays, out));
}

}  // namespace
}  // namespace occam
