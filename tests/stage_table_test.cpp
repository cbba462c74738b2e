// The stage table (experiment/plan/stage_table.h): declared once, read by every loop over the
// stages, each stage after the stages it reads.
#include <algorithm>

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

TEST(StageTable, EveryKeyIsMadeByARowThatReadsNoLaterKey) {
  for (const StageDef& stage : stage_table()) {
    if (!stage.key) continue;
    const auto maker = std::find_if(stage_table().begin(), stage_table().end(), [&](const auto& s) {
      return s.key == stage.key && s.make_key;
    });
    ASSERT_NE(maker, stage_table().end()) << stage.name << ": no row makes its key";
    EXPECT_EQ(std::count_if(stage_table().begin(), stage_table().end(),
                            [&](const auto& s) { return s.key == stage.key && s.make_key; }),
              1)
        << stage.name << ": its key is made twice";
    for (StageId up : maker->upstream) EXPECT_LT(size_t(up), size_t(maker->id)) << maker->name;
  }
}

TEST(StageTable, CountsTheDistinctKeysOfTheFramesThatRunEachStage) {
  Point a, b;
  a.settings.scene.rays = SecondaryKind::kRefract;  // runs the refraction under its truth key
  a.frames.resize(2);
  a.frames[0].scene_key = a.frames[1].scene_key = "scene";
  a.frames[0].truth_key = "eye 0";
  a.frames[1].truth_key = "eye 1";
  a.frames[0].capture_key = a.frames[1].capture_key = "capture";
  b.frames.resize(1);
  b.frames[0].scene_key = "scene";
  b.frames[0].truth_key = "eye 0";  // shared with a's first frame
  b.frames[0].envmap_key = "cube";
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
  plan.points[0].frames[0].scene_key = "scene";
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
