// One point's method run and timed (experiment/run/stages.h, run_method) on its own stages: the
// one-call time is a call the marginal cost made, not a call of its own, and the timing's large
// batches leave no large device buffers behind in the stage a run caches.
#include <gtest/gtest.h>

#include "experiment/plan/plan.h"
#include "experiment/run/stages.h"
#include "experiment/spec/descriptor.h"
#include "support/gpu.h"

namespace occam {
namespace {

class RunMethod : public testing::GpuTest {
 protected:
  // The smallest sweep's point of `method` (a 32-texel pinhole, a 32-pixel eye) and its stages.
  void prepare(const std::string& method) {
    Descriptor d = read_descriptor(std::string(OCCAM_TEST_DATA) + "/installed_run.toml");
    apply_override(d, "intersect.method", method, {"test"});
    point_ = make_plan(d).points.at(0);
    scene_ = build_scene_stage(point_);
    truth_ = build_truth_stage(*scene_, point_, point_.frames.at(0).eye, &context());
    if (method == "envmap")
      envmap_ = build_envmap_stage(context(), *scene_, point_);
    else
      capture_ = build_capture_stage(context(), *scene_, point_);
    ASSERT_FALSE(truth_->rays.rays.empty());
    timing_.min_batch_ms = 1;  // what is under test is which calls ran, not how long
  }
  MethodRun run(bool timed) {
    return run_method(point_, *truth_, capture_.get(), envmap_.get(), timed ? &timing_ : nullptr);
  }
  size_t rays() const { return truth_->rays.rays.size(); }

  Point point_;
  std::unique_ptr<SceneStage> scene_;
  std::unique_ptr<TruthStage> truth_;
  std::unique_ptr<CaptureStage> capture_;
  std::unique_ptr<EnvmapStage> envmap_;
  MarginalCostOptions timing_;
};

TEST_F(RunMethod, TheOneCallTimeIsTheMarginalCostsCallOnTheRays) {
  prepare("curve");
  const MethodRun timed = run(true);
  ASSERT_TRUE(timed.cost);
  ASSERT_TRUE(timed.cost->one_copy_ms);
  EXPECT_EQ(timed.time_ms, *timed.cost->one_copy_ms);
  EXPECT_EQ(timed.outcomes.size(), rays());
  // Untimed, the one call is its own, after the warm-up, and answers as the timed run did.
  const MethodRun untimed = run(false);
  EXPECT_FALSE(untimed.cost);
  EXPECT_GT(untimed.time_ms, 0.0);
  ASSERT_EQ(untimed.outcomes.size(), timed.outcomes.size());
  size_t differ = 0;
  for (size_t i = 0; i < timed.outcomes.size(); ++i)
    differ += timed.outcomes[i].hit() != untimed.outcomes[i].hit() ||
              timed.outcomes[i].texel != untimed.outcomes[i].texel;
  EXPECT_EQ(differ, 0u);
}

TEST_F(RunMethod, TimingLeavesTheBatchBuffersAtThePointsRays) {
  prepare("curve");
  const MethodRun timed = run(true);
  ASSERT_TRUE(timed.cost);
  EXPECT_GE(timed.cost->largest_batch, 4 * rays());  // the buffers grew that far
  EXPECT_EQ(capture_->gpu->batch_capacity(), rays());
}

TEST_F(RunMethod, TimingLeavesTheEnvironmentMapsBatchBuffersAtThePointsRays) {
  prepare("envmap");
  const MethodRun timed = run(true);
  ASSERT_TRUE(timed.cost);
  EXPECT_GE(timed.cost->largest_batch, 4 * rays());
  EXPECT_EQ(envmap_->gpu->batch_capacity(), rays());
}

}  // namespace
}  // namespace occam
