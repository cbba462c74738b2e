// Screen-space reflections (method ssr): the eye's own buffer as a stage of its own, searched as
// engines search it, so what the eye cannot see is never answered.
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "experiment/plan/plan.h"
#include "experiment/run/runner.h"
#include "experiment/run/stages.h"
#include "experiment/spec/descriptor.h"
#include "store/store_layout.h"
#include "support/gpu.h"

namespace occam {
namespace {

// The default scene: the eye's 12-degree view holds the reflector's specular region, not the
// object it reflects.
constexpr const char* kOffScreen = R"(
[experiment]
name = "ssr_off_screen"
[scene]
object = "procedural:sphere"
eye_resolution = 48
[impostor]
camera = "pinhole"
resolution = 64
[metrics]
capture_error = false
[outputs]
images = false
)";

// The scene with `extra` lines of its own (a [scene] key goes in a section of its own).
Descriptor descriptor(const std::string& extra) {
  return parse_descriptor(std::string(kOffScreen) + extra, "ssr.toml");
}

TEST(SsrPlan, EachFrameHasTheBufferOfItsOwnEyeAndNoCapture) {
  const Plan plan = make_plan(descriptor(R"(
[intersect]
method = "ssr"
[scene.eye_path]
kind = "orbit"
frames = 3
to_deg = 20.0
[sweep]
"impostor.resolution" = [32, 64]
)"));
  ASSERT_EQ(plan.points.size(), 1u);  // the impostor's resolution is not the buffer's
  const Point& p = plan.points[0];
  EXPECT_EQ(p.text("impostor.camera"), "eye");
  std::set<std::string> buffers;
  for (const Frame& f : p.frames) {
    EXPECT_TRUE(f.key(StageId::kCapture).empty());
    buffers.insert(f.key(StageId::kEyeBuffer));
  }
  EXPECT_EQ(buffers.size(), 3u);
  EXPECT_EQ(plan.stages[StageId::kEyeBuffer], 3u);
  EXPECT_EQ(plan.stages[StageId::kCapture], 0u);
}

class Ssr : public testing::GpuTest {
 protected:
  // Each method's share of the truth hits it covered, by running the descriptor.
  std::map<std::string, double> coverage_by_method(const Descriptor& d) {
    const Plan plan = make_plan(d);
    RunOptions options;
    options.results_root =
        std::filesystem::temp_directory_path() / ("occam_ssr_" + std::to_string(::getpid()));
    const RunSummary run = run_experiment(d, plan, options);
    EXPECT_EQ(run.failed, 0u);
    EXPECT_EQ(run.ran, plan.stages);
    std::map<std::string, double> coverage;
    for (const Point& p : plan.points) {
      std::ifstream in(store::point_dir(run.dir, p.id) / store::kMetricsFile);
      const nlohmann::json m = nlohmann::json::parse(in)["metrics"];
      EXPECT_GT(m["truth_hits"].get<double>(), 100) << p.text("intersect.method");
      coverage[p.text("intersect.method")] = m["coverage"].get<double>();
      // Every method's time includes what it captured: the impostor, the cube map or the buffer.
      std::ifstream again(store::point_dir(run.dir, p.id) / store::kMetricsFile);
      EXPECT_GT(nlohmann::json::parse(again)["capture"]["capture_ns_per_ray"].get<double>(), 0.0)
          << p.text("intersect.method");
    }
    std::filesystem::remove_all(options.results_root);
    return coverage;
  }
};

TEST_F(Ssr, AnswersNothingTheEyeCannotSeeWhereTheImpostorAnswersIt) {
  const std::map<std::string, double> c = coverage_by_method(descriptor(R"(
[sweep]
"intersect.method" = ["ssr", "hierarchical", "envmap"]
)"));
  EXPECT_LT(c.at("ssr"), 0.1);
  EXPECT_GT(c.at("hierarchical"), 0.9);
}

TEST_F(Ssr, CpuAndVulkanAgreeWhereTheEyeSeesTheObject) {
  Descriptor d = descriptor(R"(
[intersect]
method = "ssr"
)");
  apply_override(d, "scene.eye_fov_y_deg", 100.0, {"test"});
  apply_override(d, "scene.eye_resolution", int64_t(128), {"test"});
  const Point p = make_plan(d).points.at(0);
  const auto scene = build_scene_stage(p);
  const auto truth = build_truth_stage(*scene, p, p.frames.at(0).eye, &context());
  const auto buffer = build_eye_buffer_stage(context(), *scene, p, p.frames.at(0).eye);
  Point on_cpu = p;
  on_cpu.settings.intersect.device = Device::kCpu;
  Point on_vulkan = p;
  on_vulkan.settings.intersect.device = Device::kVulkan;
  const MethodRun cpu = run_method(on_cpu, *truth, buffer.get(), nullptr, nullptr);
  const MethodRun gpu = run_method(on_vulkan, *truth, buffer.get(), nullptr, nullptr);
  size_t same = 0, hits = 0, truth_hits = 0;
  for (size_t i = 0; i < cpu.outcomes.size(); ++i) {
    same += cpu.outcomes[i].hit() == gpu.outcomes[i].hit() &&
            cpu.outcomes[i].reason == gpu.outcomes[i].reason;
    hits += cpu.outcomes[i].hit();
    truth_hits += truth->truth[i].hit();
  }
  EXPECT_GE(double(same), 0.99 * double(cpu.outcomes.size()));
  // With the object in view the buffer answers part of what the reflector shows, not all: the
  // sides of it the eye does not see are missing.
  EXPECT_GT(double(hits), 0.2 * double(truth_hits));
  EXPECT_LT(double(hits), 0.9 * double(truth_hits));
}

}  // namespace
}  // namespace occam
