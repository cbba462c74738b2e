// The planner and the store: stages run once per key, camera axes apply to their camera only,
// and the run writes what the manifest says.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "experiment/descriptor.h"
#include "experiment/plan.h"
#include "experiment/runner.h"
#include "support/gpu.h"

namespace occam {
namespace {

const std::string kSweep = std::string(OCCAM_TEST_DATA) + "/sweep_stride.toml";

TEST(Plan, EightStridesTimesTwoCamerasCaptureTwice) {
  const Descriptor d = read_descriptor(kSweep);
  const Plan plan = make_plan(d);
  EXPECT_EQ(plan.points.size(), 16u);
  EXPECT_EQ(plan.stages.captures, 2u);
  EXPECT_EQ(plan.stages.scenes, 1u);
  EXPECT_EQ(plan.stages.ground_truths, 1u);
  EXPECT_EQ(plan.stages.refractions, 0u);  // reflected rays: no refraction stage
  size_t with_spoc_keys = 0;
  for (const Point& p : plan.points) {
    const bool spoc = p.text("impostor.camera") == "spoc";
    EXPECT_EQ(p.params.count("spoc.displacement"), spoc ? 1u : 0u)
        << "a pinhole point carries a SPOC parameter";
    with_spoc_keys += spoc;
  }
  EXPECT_EQ(with_spoc_keys, 8u);
}

TEST(Plan, CameraAxesDoNotMultiplyOtherCameras) {
  Descriptor d = read_descriptor(kSweep);
  SweepAxis axis;
  axis.keys = {"spoc.ramp_end"};
  for (double v : {-0.25, 0.0, 0.5}) axis.values.push_back({{v, {"test"}}});
  d.axes.push_back(axis);
  const Plan plan = make_plan(d);
  EXPECT_EQ(plan.points.size(), 8u + 8u * 3u);  // pinhole x 8 strides, spoc x 8 strides x 3 ramps
  EXPECT_EQ(plan.stages.captures, 1u + 3u);
}

TEST(Plan, RefractedRaysRunTheRefractionStage) {
  Descriptor d = read_descriptor(kSweep);
  apply_override(d, "scene.rays", std::string("refract"), {"--set scene.rays"});
  EXPECT_EQ(make_plan(d).stages.refractions, 1u);
}

TEST(Plan, PointIdsDependOnParametersNotOrder) {
  const Plan a = make_plan(read_descriptor(kSweep));
  Descriptor d = read_descriptor(kSweep);
  std::reverse(d.axes.begin(), d.axes.end());
  const Plan b = make_plan(d);
  std::set<std::string> ids_a, ids_b;
  for (const Point& p : a.points) ids_a.insert(p.id);
  for (const Point& p : b.points) ids_b.insert(p.id);
  EXPECT_EQ(ids_a, ids_b);
}

class Experiment : public testing::GpuTest {};

TEST_F(Experiment, RunWritesTheStoreAndCountsStages) {
  const Descriptor d = read_descriptor(kSweep);
  const Plan plan = make_plan(d);
  RunOptions options;
  options.results_root =
      std::filesystem::temp_directory_path() / ("occam_exp_" + std::to_string(::getpid()));
  const RunSummary first = run_experiment(d, plan, options);
  EXPECT_EQ(first.computed, 16u);
  EXPECT_EQ(first.failed, 0u);
  EXPECT_EQ(first.ran.captures, 2u);
  EXPECT_EQ(first.ran.ground_truths, 1u);
  EXPECT_EQ(first.ran.refractions, 0u);
  std::ifstream manifest(first.dir / "manifest.json");
  const nlohmann::json m = nlohmann::json::parse(manifest);
  EXPECT_EQ(m["stage_runs"]["capture"], 2);
  EXPECT_FALSE(m["git_revision"].get<std::string>().empty());
  for (const Point& p : plan.points) {
    EXPECT_TRUE(std::filesystem::exists(first.dir / p.id / "params.json"));
    EXPECT_TRUE(std::filesystem::exists(first.dir / p.id / "metrics.json"));
  }
  std::ifstream csv(first.dir / "results.csv");
  const size_t lines = size_t(std::count(std::istreambuf_iterator<char>(csv), {}, '\n'));
  EXPECT_EQ(lines, 1u + 16u);
  // A rerun finds everything finished and computes nothing.
  const RunSummary second = run_experiment(d, plan, options);
  EXPECT_EQ(second.computed, 0u);
  EXPECT_EQ(second.skipped, 16u);
  EXPECT_EQ(second.ran.captures, 0u);
  std::filesystem::remove_all(options.results_root);
}

}  // namespace
}  // namespace occam
