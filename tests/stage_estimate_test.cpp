// --dry-run's stage estimates (experiment/plan/stage_estimate.h): a stage run is measured where a
// recorded point of the plan shares its key, taken at the median of the folder's records
// elsewhere, and has no estimate where nothing there recorded its time.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiment/plan/stage_estimate.h"
#include "store/store_layout.h"
#include "support/scratch_folder.h"

namespace occam {
namespace {

using StageEstimateTest = testing::ScratchFolderTest;

Point planned(const std::string& id, const std::string& capture, size_t frames) {
  Point p;
  p.id = id;
  p.scene_key = "scene";
  p.capture_key = capture;
  p.frames.resize(frames);
  for (Frame& f : p.frames) {
    f.key(StageId::kScene) = "scene";
    f.key(StageId::kCapture) = capture;
  }
  return p;
}

void record(const std::filesystem::path& store, const std::string& id, const nlohmann::json& j) {
  std::filesystem::create_directories(store / id);
  std::ofstream(store / id / store::kMetricsFile) << j.dump();
}

const StageEstimate& stage(const std::vector<StageEstimate>& all, const std::string& name) {
  for (const StageEstimate& e : all)
    if (e.stage == name) return e;
  throw std::runtime_error("no stage " + name);
}

TEST_F(StageEstimateTest, MeasuredWhereRecordedElseAtTheMedian) {
  Plan plan;
  // a and b share a capture; d has two frames.
  plan.points = {planned("a", "c1", 1), planned("b", "c1", 1), planned("c", "c2", 1),
                 planned("d", "c3", 2)};
  plan.stages = count_stages(plan.points);
  record(root_, "a",
         {{"capture", {{"capture_wall_ms", 10.0}, {"exact_ms", 5.0}}},
          {"metrics", {{"time_ms", 0.25}, {"intersection_wall_ms", 2.0}}}});
  // A point of an earlier sweep, not in this plan, and one that failed.
  record(root_, "x",
         {{"capture", {{"capture_wall_ms", 30.0}}},
          {"metrics", {{"time_ms", 0.5}, {"intersection_wall_ms", 4.0}}}});
  std::filesystem::create_directories(root_ / "c");
  std::ofstream(root_ / "c" / store::kErrorFile) << "{}";

  const std::vector<StageEstimate> all = estimate_stages(plan, root_);
  ASSERT_EQ(all.size(), kStageCount + 2);  // every stage, then metrics and outputs
  const StageEstimate& capture = stage(all, "capture");
  EXPECT_EQ(capture.runs, 3u);
  EXPECT_EQ(capture.measured, 1u);
  EXPECT_EQ(capture.recorded, 2u);
  ASSERT_TRUE(capture.ms);
  // c1 measured, c2 and c3 at the median of 15 and 30.
  EXPECT_DOUBLE_EQ(*capture.ms, 15.0 + 2 * 22.5);
  const StageEstimate& intersection = stage(all, "intersection");
  EXPECT_EQ(intersection.runs, 5u);
  EXPECT_EQ(intersection.measured, 1u);
  ASSERT_TRUE(intersection.ms);
  // The stage's wall time, not one call's (time_ms).
  EXPECT_DOUBLE_EQ(*intersection.ms, 2.0 + 4 * 3.0);
  EXPECT_FALSE(stage(all, "scene load").ms);
  EXPECT_FALSE(stage(all, "refraction").ms);

  const std::string text = describe_estimates(all, root_);
  EXPECT_NE(text.find("capture: 3 run(s), about 60 ms (1 measured, 2 at the median of the 2 "
                      "recorded)"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("scene load: 1 run(s), no estimate available"), std::string::npos) << text;
  EXPECT_NE(text.find("together: about 74 ms"), std::string::npos) << text;
}

TEST_F(StageEstimateTest, NoEstimateWhereNothingWasRecorded) {
  Plan plan;
  plan.points = {planned("a", "c1", 1)};
  plan.stages = count_stages(plan.points);
  for (const std::filesystem::path& store : {root_, root_ / "no_such_folder"}) {
    const std::vector<StageEstimate> all = estimate_stages(plan, store);
    for (const StageEstimate& e : all) EXPECT_FALSE(e.ms) << e.stage;
    const std::string text = describe_estimates(all, store);
    EXPECT_NE(text.find("capture: 1 run(s), no estimate available (no point there recorded its "
                        "time)"),
              std::string::npos)
        << text;
    EXPECT_EQ(text.find("together"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace occam
