#pragma once
// What `occam run --dry-run` estimates each stage of a plan to cost: the times earlier runs
// recorded in the same results folder (each finished point's metrics.json). A stage run whose
// key a recorded point of the plan shares is measured; the plan's other runs of that stage are
// taken at the median of every run of it the folder recorded. The stages whose times points
// record: capture (capture.capture_wall_ms, with capture.exact_ms where a raster capture was
// measured against an exact one),
// intersection (metrics.intersection_wall_ms, each frame's: every call of the method and of the
// exact trace's timing, where metrics.time_ms is one call) and refraction (refraction.exact_ms,
// exit_method_ms and exit_capture_ms); the others have no estimate.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiment/plan/plan.h"

namespace occam {

struct StageEstimate {
  std::string stage;                // as describe() names it
  size_t runs = 0;                  // how many times the plan runs it
  bool recorded_by_points = false;  // whether points record its time at all
  size_t measured = 0;              // runs whose own time the folder holds
  size_t recorded = 0;              // runs of it the folder holds, of any point
  std::optional<double> ms;         // empty where no time of it is recorded (or none runs)
};

// Every stage describe() lists, in its order.
std::vector<StageEstimate> estimate_stages(const Plan& plan, const std::filesystem::path& store);

// A line per stage: its estimate and what it rests on, or that no estimate is available.
std::string describe_estimates(const std::vector<StageEstimate>& estimates,
                               const std::filesystem::path& store);

}  // namespace occam
