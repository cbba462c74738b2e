// The stage table (experiment/plan/stage_table.h): declared once, read by every loop over the
// stages, each stage after the stages it reads.
#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "experiment/plan/plan.h"
#include "experiment/plan/stage_estimate.h"
#include "experiment/plan/stage_table.h"

namespace occam {
namespace {

TEST(StageTable, EachStageIsAtItsIdAfterTheStagesItReads) {
  const auto& table = stage_table();
  for (size_t i = 0; i < table.size(); ++i) {
    EXPECT_EQ(size_t(table[i].id), i) << table[i].name;
    for (StageId up : table[i].upstream)
      EXPECT_LT(size_t(up), i) << table[i].name << " reads a stage listed after it";
  }
}

TEST(StageTable, EveryKeyedStageHasANameOfItsOwnInThePlanFile) {
  std::set<std::string_view> names;
  for (const StageDef& stage : stage_table()) {
    if (!stage.make_key) continue;
    EXPECT_FALSE(stage.key_name.empty()) << stage.name;
    EXPECT_TRUE(names.insert(stage.key_name).second) << stage.name << ": its key's name is taken";
  }
}

TEST(StageTable, CountsTheDistinctKeysOfTheFramesThatRunEachStage) {
  Point a, b;
  a.settings.scene.rays = SecondaryKind::kRefract;  // runs the refraction under its rays' key
  a.frames.resize(2);
  a.frames[0].key(StageId::kScene) = a.frames[1].key(StageId::kScene) = "scene";
  a.frames[0].key(StageId::kGroundTruth) = a.frames[0].key(StageId::kRefraction) = "eye 0";
  a.frames[1].key(StageId::kGroundTruth) = a.frames[1].key(StageId::kRefraction) = "eye 1";
  a.frames[0].key(StageId::kCapture) = a.frames[1].key(StageId::kCapture) = "capture";
  b.frames.resize(1);
  b.frames[0].key(StageId::kScene) = "scene";
  b.frames[0].key(StageId::kGroundTruth) = b.frames[0].key(StageId::kRefraction) =
      "eye 0";  // shared with a's first frame
  b.frames[0].key(StageId::kEnvmapCapture) = "cube";
  const StageCounts c = count_stages({a, b});
  EXPECT_EQ(c[StageId::kScene], 1u);
  EXPECT_EQ(c[StageId::kGroundTruth], 2u);
  EXPECT_EQ(c[StageId::kRefraction], 2u);  // a's two eyes; b reflects
  EXPECT_EQ(c[StageId::kReference], 0u);   // no frame has a reference key
  EXPECT_EQ(c[StageId::kCapture], 1u);
  EXPECT_EQ(c[StageId::kEnvmapCapture], 1u);
  EXPECT_EQ(c[StageId::kIntersection], 3u);  // one a frame
}

TEST(StageTable, TheDryRunDescribesAndEstimatesEveryStageInTheTablesOrder) {
  Plan plan;
  plan.points.resize(1);
  plan.points[0].frames.resize(1);
  plan.points[0].frames[0].key(StageId::kScene) = "scene";
  plan.stages = count_stages(plan.points);
  const std::string text = describe(plan, Descriptor{});
  size_t at = 0;
  for (const StageDef& stage : stage_table()) {
    const size_t found = text.find(std::string(stage.name) + " ", at);
    ASSERT_NE(found, std::string::npos) << stage.name << " missing or out of order in\n" << text;
    at = found;
  }
  const std::vector<StageEstimate> estimates = estimate_stages(plan, "no such folder");
  ASSERT_GE(estimates.size(), stage_table().size());
  for (size_t i = 0; i < stage_table().size(); ++i)
    EXPECT_EQ(estimates[i].stage, stage_table()[i].name);
}

}  // namespace
}  // namespace occam
