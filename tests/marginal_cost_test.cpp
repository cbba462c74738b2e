// The marginal cost per ray (intersect/marginal_cost.h) on calls whose cost is known: a fixed part
// and a per-ray part, so the fit must give both back, and its batches must be long enough to time.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "intersect/marginal_cost.h"

namespace occam {
namespace {

// A call that costs `fixed_ms` plus `ns` per ray, recording the batch sizes it was asked for.
struct KnownCost {
  size_t rays;
  double fixed_ms, ns;
  std::vector<size_t> asked;
  double operator()(size_t copies) {
    asked.push_back(copies);
    return fixed_ms + 1e-6 * ns * double(copies * rays);
  }
};

TEST(MarginalCost, SeparatesTheFixedPartFromThePerRayPart) {
  KnownCost call{2741, 0.4, 50.0, {}};
  const MarginalCost c = measure_marginal_cost(call.rays, std::ref(call));
  EXPECT_NEAR(c.ns_per_ray, 50.0, 1e-6);
  EXPECT_NEAR(c.submit_ms, 0.4, 1e-9);
  // One call of the point's rays reads (0.4 + 0.137) ms / 2741 = 196 ns a ray: the fixed part
  // would pose as four times the method's cost.
  EXPECT_GT((call.fixed_ms + 1e-6 * call.ns * 2741) / 2741 * 1e6, 3.9 * c.ns_per_ray);
  // Every fitted batch ran at least the minimum time, and the largest four times the smallest.
  EXPECT_GE(call.fixed_ms + 1e-6 * call.ns * double(c.smallest_batch), 20.0);
  EXPECT_EQ(c.largest_batch, 4 * c.smallest_batch);
  EXPECT_EQ(size_t(c.runs), call.asked.size());
}

TEST(MarginalCost, StopsGrowingAtTheRayBound) {
  KnownCost call{1000, 0.1, 1.0, {}};  // 1 ns a ray: 20 ms would need 20M rays
  MarginalCostOptions options;
  options.max_rays = 400000;
  const MarginalCost c = measure_marginal_cost(call.rays, std::ref(call), options);
  for (size_t copies : call.asked) EXPECT_LE(copies * call.rays, options.max_rays);
  EXPECT_NEAR(c.ns_per_ray, 1.0, 1e-6);
}

TEST(MarginalCost, ANoisyLineTiltedBelowZeroFallsBackToTheMeanCost) {
  // Time that falls as batches grow (a clock disturbed by other work): no honest slope.
  const auto falling = [](size_t copies) { return 30.0 - 0.01 * double(copies); };
  const MarginalCost c = measure_marginal_cost(100, falling);
  EXPECT_GT(c.ns_per_ray, 0.0);
  EXPECT_EQ(c.submit_ms, 0.0);
  EXPECT_NEAR(c.ns_per_ray, 1e6 * (30.0 - 0.01 * 4.0) / 400.0, 1e-6);
}

TEST(MarginalCost, NoRaysAndBrokenClocksGiveFiniteNumbers) {
  EXPECT_EQ(measure_marginal_cost(0, [](size_t) { return 1.0; }).ns_per_ray, 0.0);
  const MarginalCost c = measure_marginal_cost(10, [](size_t) { return std::nan(""); });
  EXPECT_TRUE(std::isfinite(c.ns_per_ray));
  EXPECT_TRUE(std::isfinite(c.submit_ms));
}

TEST(MarginalCost, FitsALineThroughTheOriginForOneSize) {
  const std::vector<double> rays = {100, 100}, ms = {1.0, 1.0};
  const CostLine line = fit_cost_line(rays, ms);
  EXPECT_DOUBLE_EQ(line.ns_per_ray, 1e4);
  EXPECT_DOUBLE_EQ(line.fixed_ms, 0.0);
}

TEST(MarginalCost, ReplicatesRaysInOrder) {
  std::vector<Ray> rays(3);
  for (int i = 0; i < 3; ++i) rays[size_t(i)].t_min = i;
  const std::vector<Ray> r = replicated(rays, 2);
  ASSERT_EQ(r.size(), 6u);
  for (size_t i = 0; i < r.size(); ++i) EXPECT_EQ(r[i].t_min, double(i % 3));
}

}  // namespace
}  // namespace occam
