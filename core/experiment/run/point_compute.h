#pragma once
// Computes one point of a plan: each of its frames' stages once per key (kept in the run's
// caches), its method on every frame, and its record for metrics.json, with its images and ray
// records in its folder.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "experiment/plan/plan.h"
#include "experiment/run/stage_caches.h"
#include "experiment/run/stages.h"
#include "intersect/marginal_cost.h"

namespace occam {

namespace vk {
class Context;
}

// A frame's costs per ray: its method's and the exact trace's on its rays.
struct FrameCosts {
  std::optional<MarginalCost> method, exact;
};

// The method's run on a frame's rays (`truth`) scored against its truth and the scene's
// `reference`: the "metrics" of metrics.json. `capture` or, for envmap, `envmap` answered it.
MethodMetrics score_run(const Point& p, const SceneStage& scene, const TruthStage& truth,
                        const ReferenceSet& reference, const MethodRun& run,
                        const CaptureStage* capture, const EnvmapStage* envmap,
                        const FrameCosts& costs);

// The machine as a record names it: system, release, architecture and cores.
std::string machine();

// The point's record (metrics.json without its warnings and finish time). Its first frame is
// timed per ray by `timing` (none: untimed); the stages it ran are counted in `ran`.
nlohmann::json compute_point(const vk::Context& ctx, const Point& p, StageCaches& caches,
                             StageCounts& ran, const std::filesystem::path& dir,
                             const MarginalCostOptions* timing);

}  // namespace occam
