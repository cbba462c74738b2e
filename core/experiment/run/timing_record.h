#pragma once
// How a point's times per ray were taken, as its metrics.json records it: `"timing"`, the
// options of intersect/marginal_cost.h its method and exact trace were timed with, absent where
// the point was computed untimed (`occam score --tune`). A run that times its points reuses a
// finished point only where that record is at least as thorough as what the run asks for.
#include <nlohmann/json.hpp>

#include "intersect/marginal_cost.h"

namespace occam {

nlohmann::json timing_record(const MarginalCostOptions& options);

// Whether metrics.json `point` was timed at least as thoroughly as `asked`: batches at least as
// long, at least as many repeats, a ray bound at least as high.
bool timed_at_least(const nlohmann::json& point, const MarginalCostOptions& asked);

}  // namespace occam
