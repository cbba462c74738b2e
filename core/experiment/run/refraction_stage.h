#pragma once
// The refraction stage of a point whose rays refract into solid glass: the exact paths through
// the glass, the rays the point's exit method sends on, and how far those are from exact.
// Planned only for points with scene.rays = "refract" (StageId::kRefraction).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "experiment/plan/plan.h"
#include "groundtruth/embree_tracer.h"
#include "refract/glass_face_map.h"
#include "refract/refraction_rays.h"

namespace occam {
namespace vk {
class Context;
}

struct RefractionStage {
  ExitRays exit;                         // what the exit method sends on to the impostor
  std::optional<RefractionPaths> exact;  // none for glass with no inside (a plane)
  // Wall clock: the exact paths, the exit method (exact: converting the paths; back_search: its
  // search, with the back-face capture apart).
  double exact_ms = 0, method_ms = 0, method_capture_ms = 0;
};

// The face maps the point's exit method reads (the back faces for back_search and wyman05, the
// faces of scene.face_layer_pairs spans for tir_k), through scene.face_map_camera, captured
// exactly or on Vulkan (scene.face_map_capture = "raster": `context` must be given).
std::vector<std::unique_ptr<GlassFaceMap>> capture_face_maps(const Point& p, ExitMethod method,
                                                             const Reflector& glass,
                                                             const GlassSurface& surface,
                                                             const Eye& eye,
                                                             const vk::Context* context);

// The point's glass (its reflector's shape, index 1 / scene.eta) seen from `eye` (a frame's) at
// `resolution`, the object traced by `object`.
RefractionStage build_refraction_stage(const Point& p, const Reflector& glass, const Eye& eye,
                                       const EmbreeTracer& object, int resolution,
                                       const vk::Context* context);

nlohmann::json exit_agreement_json(const ExitAgreement& a);

}  // namespace occam
