// The stage times a run records and --dry-run estimates from (experiment/plan/stage_estimate.h): a
// finished sweep's estimate is what its points recorded.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiment/plan/plan.h"
#include "experiment/plan/stage_estimate.h"
#include "experiment/run/runner.h"
#include "experiment/spec/descriptor.h"
#include "store/store_layout.h"
#include "support/gpu.h"

namespace occam {
namespace {

class StageTimes : public testing::GpuTest {
 protected:
  void TearDown() override {
    std::filesystem::remove_all(root_);
    GpuTest::TearDown();
  }
  // The smallest sweep (two methods on one 32-texel pinhole capture), run and read back.
  std::vector<nlohmann::json> run(const Descriptor& d, const Plan& plan) {
    RunOptions options;
    options.results_root = root_;
    options.timing->min_batch_ms = 1;
    const RunSummary summary = run_experiment(d, plan, options);
    EXPECT_EQ(summary.failed, 0u);
    dir_ = summary.dir;
    std::vector<nlohmann::json> points;
    for (const Point& p : plan.points) {
      std::ifstream in(store::point_dir(dir_, p.id) / store::kMetricsFile);
      points.push_back(nlohmann::json::parse(in));
    }
    return points;
  }
  static double estimate(const std::vector<StageEstimate>& all, const std::string& stage) {
    for (const StageEstimate& e : all)
      if (e.stage == stage) return e.ms.value_or(-1.0);
    return -1.0;
  }

  const std::filesystem::path root_ =
      std::filesystem::temp_directory_path() / ("occam_stage_times_" + std::to_string(::getpid()));
  std::filesystem::path dir_;
};

Descriptor smallest_sweep() {
  return read_descriptor(std::string(OCCAM_TEST_DATA) + "/installed_run.toml");
}

TEST_F(StageTimes, TheIntersectionEstimateIsTheStagesRecordedWallTime) {
  const Descriptor d = smallest_sweep();
  const Plan plan = make_plan(d);
  const std::vector<nlohmann::json> points = run(d, plan);
  double recorded = 0;
  for (const nlohmann::json& p : points) {
    const nlohmann::json& m = p["metrics"];
    ASSERT_TRUE(m["intersection_wall_ms"].is_number()) << p["point"];
    // The stage made many calls of the method, the one call among them.
    EXPECT_GT(m["intersection_wall_ms"].get<double>(), m["time_ms"].get<double>());
    recorded += m["intersection_wall_ms"].get<double>();
  }
  EXPECT_DOUBLE_EQ(estimate(estimate_stages(plan, dir_), "intersection"), recorded);
}

// An exact capture is the capture stage: counted once, not once more as an exact capture beside it.
TEST_F(StageTimes, AnExactCaptureIsEstimatedOnce) {
  Descriptor d = smallest_sweep();
  apply_override(d, "impostor.capture", std::string("exact"), {"test"});
  const Plan plan = make_plan(d);
  ASSERT_EQ(plan.stages[StageId::kCapture], 1u);
  const std::vector<nlohmann::json> points = run(d, plan);
  const nlohmann::json& capture = points.at(0)["capture"];
  EXPECT_DOUBLE_EQ(estimate(estimate_stages(plan, dir_), "capture"),
                   capture["capture_wall_ms"].get<double>());
}

// Without ground truth a point records its counts and the times a scored point records.
TEST_F(StageTimes, APointWithoutTruthRecordsTheSameTimes) {
  Descriptor d = smallest_sweep();
  apply_override(d, "metrics.ground_truth", false, {"test"});
  const Plan plan = make_plan(d);
  for (const nlohmann::json& p : run(d, plan)) {
    std::set<std::string> keys;
    for (auto it = p["metrics"].begin(); it != p["metrics"].end(); ++it) keys.insert(it.key());
    EXPECT_EQ(keys, (std::set<std::string>{"hits", "intersection_wall_ms", "ns_per_ray", "rays",
                                           "speedup_vs_exact", "submit_ms", "time_ms", "timed_rays",
                                           "timer"}));
    EXPECT_GT(p["metrics"]["timed_rays"].get<size_t>(), 0u);
    EXPECT_GT(p["metrics"]["speedup_vs_exact"].get<double>(), 0.0);
  }
}

}  // namespace
}  // namespace occam
