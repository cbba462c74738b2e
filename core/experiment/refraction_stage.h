#pragma once
// The refraction stage of a point whose rays refract into solid glass: the exact paths through
// the glass, the rays the point's exit method sends on, and how far those are from exact.
// Planned only for points with scene.rays = "refract" (StageCounts::refractions).
#include <optional>

#include <nlohmann/json_fwd.hpp>

#include "experiment/plan.h"
#include "groundtruth/embree_tracer.h"
#include "reflect/refraction_rays.h"

namespace occam {

struct RefractionStage {
  ExitRays exit;                         // what the exit method sends on to the impostor
  std::optional<RefractionPaths> exact;  // none for glass with no inside (a plane)
  // Wall clock: the exact paths, the exit method (exact: converting the paths; back_search: its
  // search, with the back-face capture apart).
  double exact_ms = 0, method_ms = 0, method_capture_ms = 0;
};

// The point's glass (its reflector's shape, index 1 / scene.eta) seen from `eye` (a frame's) at
// `resolution`, the object traced by `object`.
RefractionStage build_refraction_stage(const Point& p, const Reflector& glass, const Eye& eye,
                                       const EmbreeTracer& object, int resolution);

nlohmann::json exit_agreement_json(const ExitAgreement& a);

}  // namespace occam
