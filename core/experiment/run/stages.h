#pragma once
// The stages of one experiment point. Each is a function of its inputs, so points that share a
// stage key share its output (see Plan).
#include <memory>
#include <optional>
#include <vector>

#include "capture/raster_capture.h"
#include "experiment/plan/plan.h"
#include "experiment/plan/point_rays.h"
#include "groundtruth/embree_tracer.h"
#include "impostor/impostor.h"
#include "intersect/environment_map.h"
#include "intersect/gpu_intersect.h"
#include "intersect/marginal_cost.h"
#include "metrics/impostor_compare.h"
#include "metrics/reference_set.h"
#include "metrics/reflection_metrics.h"
#include "reflect/secondary_rays.h"
#include "refract/refraction_rays.h"
#include "scene/shape_parameters.h"

namespace occam {
namespace vk {
class Context;
}

struct SceneStage {
  Scene scene;
  std::unique_ptr<EmbreeTracer> tracer;
  BoundingSphere bounds;
  double bvh_ms = 0;  // building the tracer's BVH (steady clock): the exact method's per-frame cost
};

struct TruthStage {
  SecondaryRays rays;
  std::vector<Hit> truth;             // empty when metrics.ground_truth is off
  double trace_ms = 0;                // tracing the truth (steady clock)
  std::optional<ExitAgreement> exit;  // refracted rays: the exit method against the exact path
  // Refracted rays, wall clock (core/experiment/run/refraction_stage.h).
  double exact_ms = 0, exit_method_ms = 0, exit_capture_ms = 0;
  // Tracing these rays exactly, per ray: measured once, by the first point timed on them.
  std::optional<MarginalCost> exact_cost;
};

// SPOC-style cameras: texels whose sample is hidden from the impostor centre, which a pinhole there
// cannot see.
struct SilhouetteSamples {
  size_t count = 0;   // per impostor
  size_t useful = 0;  // of those, texels an accepted hit used (set per point)
  std::vector<uint8_t> mask;
};

struct CaptureStage {
  Impostor impostor;
  CaptureTiming timing;
  std::unique_ptr<GpuIntersector> gpu;
  std::optional<SilhouetteSamples> silhouettes;
  std::optional<ImpostorAgreement> raster_vs_exact;  // raster captures: measured against Embree
  // The wall time (steady clock) of the exact capture raster_vs_exact measures against; empty
  // where none ran (an exact capture's own time is timing.wall_ms).
  std::optional<double> exact_ms;
  double resolution_lost = 0;  // linear resolution given up to a wider field of view
};

struct EnvmapStage {
  std::unique_ptr<EnvironmentMap> map;
  std::unique_ptr<GpuEnvironmentMap> gpu;
  // The captured object's bounds, which parallax_cube's proxy is made from.
  BoundingSphere object_sphere;
  Bounds3 object_box;
};

// The point's [shape] keys (those its object reads; planning dropped the rest).
ShapeParams point_shape(const Point& p);
// The object (scene/object_source.h), the reflector and the eye aimed at its specular point.
std::unique_ptr<SceneStage> build_scene_stage(const Point& p);
// The scene of `base` with its objects where `frame` has them ([scene.motion]: wobbled, then
// moved by its pose), bounded and traced anew (the BVH rebuilt and timed).
std::unique_ptr<SceneStage> moved_scene_stage(const SceneStage& base, const Frame& frame);
// The secondary rays and ground truth of the point's frame with its eye at `eye`; `context`
// captures raster face maps for refracted rays (experiment/run/refraction_stage.h).
std::unique_ptr<TruthStage> build_truth_stage(const SceneStage& s, const Point& p,
                                              const glm::dvec3& eye, const vk::Context* context);
// The scene's fixed reference (metrics/reference_set.h), once per scene and eye, at
// metrics.reference_resolution whatever the impostor's.
std::unique_ptr<ReferenceSet> build_reference_stage(const SceneStage& s, const TruthStage& t,
                                                    const Point& p);
// The point's hit tolerance in world units (metrics.hit_tolerance in its unit).
double hit_tolerance_world(const Point& p, const ReferenceSet& reference);
std::unique_ptr<CaptureStage> build_capture_stage(const vk::Context& context, const SceneStage& s,
                                                  const Point& p);
// ssr's buffer: the eye's own depth and colour at `eye` (impostor/eye_buffer.h), searched by
// hierarchical as a capture is.
std::unique_ptr<CaptureStage> build_eye_buffer_stage(const vk::Context& context,
                                                     const SceneStage& s, const Point& p,
                                                     const glm::dvec3& eye);
std::unique_ptr<EnvmapStage> build_envmap_stage(const vk::Context& context, const SceneStage& s,
                                                const Point& p);

struct MethodRun {
  std::vector<RayOutcome> outcomes;
  double time_ms = 0;  // one call on the point's rays
  std::string timer;
  std::optional<MarginalCost> cost;  // per ray, fitted over batch sizes (with `timing`)
};

// The point's method on the frame's rays: its answers, one call's time and, with `timing`, its
// marginal cost per ray (intersect/marginal_cost.h).
MethodRun run_method(const Point& p, const TruthStage& rays, CaptureStage* capture,
                     EnvmapStage* envmap, const MarginalCostOptions* timing);
// What tracing the frame's rays exactly costs per ray: Embree on the scene's BVH, on every core,
// timed as run_method times a method.
MarginalCost exact_trace_cost(const SceneStage& s, const TruthStage& t,
                              const MarginalCostOptions& timing);

}  // namespace occam
