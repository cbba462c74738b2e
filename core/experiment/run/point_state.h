#pragma once
// What the store says about one point, from its folder alone: finished (metrics.json of this
// code version), failed (error.json), started (params.json and nothing else: running, or killed)
// or missing.
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/plan/plan.h"
#include "intersect/marginal_cost.h"

namespace occam {

enum class PointState { kFinished, kFailed, kStarted, kMissing };

struct PointStatus {
  PointState state = PointState::kMissing;
  std::string error;  // the first line of error.json's message, for a failed point
};

// A point a rerun would skip: metrics.json parses and names this code version and, for a run that
// times its points per ray (`timing`), records a timing at least as thorough
// (experiment/run/timing_record.h).
bool point_finished(const std::filesystem::path& point_dir, const std::string& code_version,
                    const MarginalCostOptions* timing = nullptr);

PointStatus point_status(const std::filesystem::path& point_dir, const std::string& code_version);

// Every point of the plan in results folder `dir`, in plan order, against this code version.
// Throws an Error for a store of another schema version (store/store_layout.h).
std::vector<PointStatus> store_status(const std::filesystem::path& dir, const Plan& plan);

}  // namespace occam
