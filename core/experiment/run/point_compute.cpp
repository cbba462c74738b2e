#include "experiment/run/point_compute.h"

#include <chrono>
#include <optional>

#include <fmt/format.h>
#include <sys/utsname.h>
#include <unistd.h>
#include <glm/glm.hpp>

#include "experiment/run/frame_summary.h"
#include "experiment/run/refraction_stage.h"
#include "experiment/run/runner.h"
#include "experiment/run/timing_record.h"
#include "metrics/metrics_json.h"
#include "metrics/ray_records.h"
#include "metrics/reflection_images.h"
#include "metrics/visibility.h"
#include "util/build_info.h"
#include "util/stopwatch.h"
#include "vk/context.h"

namespace occam {

std::string machine() {
  utsname u{};
  if (uname(&u) != 0) return "unknown";
  return fmt::format("{} {} {} ({} cores)", u.sysname, u.release, u.machine,
                     sysconf(_SC_NPROCESSORS_ONLN));
}

namespace {

using Clock = std::chrono::steady_clock;

void write_images(const std::filesystem::path& dir, const SecondaryRays& rays,
                  const MethodMetrics& m, const ReferenceView& ref, const ExrAttributes& meta) {
  write_reflection_images(dir / "reflection", rays.width, rays.height, m.image, &m.position_error,
                          meta, dir / "error.png");
  write_reflection_images(dir / "truth", rays.width, rays.height, truth_image(ref), nullptr, meta);
}

// What every point of the scene was scored against: the same numbers for each camera and method.
nlohmann::json reference_json(const ReferenceSet& reference, const Point& p, double tolerance,
                              double bounding_radius) {
  nlohmann::json camera;
  for (const auto& [key, value] : reference.camera_params.values())
    camera[key] = nlohmann::json::parse(to_string(value.value));  // exact: shortest round trip
  const MetricsSettings& m = p.settings.metrics;
  const auto in_radii = [&](double length) {
    return bounding_radius > 0 ? length / bounding_radius : 0.0;
  };
  return {{"camera", "pinhole at the impostor centre, fitted to the bounding sphere"},
          {"camera_params", camera},
          {"centre", {reference.centre.x, reference.centre.y, reference.centre.z}},
          {"bounding_radius", bounding_radius},
          {"resolution", reference.options.resolution},
          {"band_width", m.band_width},
          {"band_unit", length_unit_name(m.band_unit)},
          {"band_width_world", reference.options.band_width},
          {"band_width_bounding_radii", in_radii(reference.options.band_width)},
          {"band_texels", reference.band_texels},
          {"band_depth_jump", reference.options.depth_jump},
          {"band_truth_hits", reference.band_truth_hits},
          {"hidden_truth_hits", reference.hidden_truth_hits},
          {"visibility_eps", kVisibilityEps},
          {"texel_footprint", reference.texel_footprint},
          {"impostor_texel_footprint", pinhole_texel_footprint(reference.centre, reference.bounds,
                                                               p.settings.impostor.resolution)},
          {"hit_tolerance", m.hit_tolerance},
          {"hit_tolerance_unit", length_unit_name(m.hit_tolerance_unit)},
          {"hit_tolerance_bounding_radii", in_radii(tolerance)}};
}

// A frame's rays and truth as the metrics read them, with the scene's reference.
ReferenceView view_of(const Point& p, const SceneStage& scene, const TruthStage& truth,
                      const ReferenceSet& reference) {
  return {truth.rays, truth.truth,         scene.scene,
          reference,  scene.bounds.radius, hit_tolerance_world(p, reference)};
}

// The method's times: one call's, and per ray its marginal cost against the exact trace's.
void set_timing(MethodMetrics& m, const MethodRun& run, const FrameCosts& costs) {
  m.time_ms = run.time_ms;
  m.timer = run.timer;
  m.ns_per_ray = run.outcomes.empty() ? 0 : 1e6 * run.time_ms / double(run.outcomes.size());
  if (costs.method) {
    m.ns_per_ray = costs.method->ns_per_ray;
    m.submit_ms = costs.method->submit_ms;
    m.timed_rays = costs.method->largest_batch;
  }
  if (costs.method && costs.exact && m.ns_per_ray > 0)
    m.speedup_vs_exact = costs.exact->ns_per_ray / m.ns_per_ray;
}

// What a run gives without ground truth: counts and times, no shares.
nlohmann::json run_json(const MethodRun& run, const FrameCosts& costs) {
  MethodMetrics m;
  set_timing(m, run, costs);
  size_t hits = 0;
  for (const RayOutcome& o : run.outcomes) hits += o.hit();
  nlohmann::json out = timing_json(m);
  out["rays"] = run.outcomes.size();
  out["hits"] = hits;
  return out;
}

// The exact trace's cost per ray on the point's rays (Embree on every core).
nlohmann::json exact_json(const MarginalCost& cost) {
  return {{"ns_per_ray", cost.ns_per_ray},
          {"submit_ms", cost.submit_ms},
          {"timed_rays", cost.largest_batch},
          {"timer", "cpu steady clock"}};
}

// One frame of a point scored on the point's capture: its rays and truth, its reference, the
// method's run and, with ground truth, the metrics (null without).
struct FrameResult {
  MethodRun run;
  FrameCosts costs;
  double intersection_wall_ms = 0;  // the stage: the method's calls and the exact trace's timing
  std::optional<MethodMetrics> metrics;
  const TruthStage* truth = nullptr;
  const ReferenceSet* reference = nullptr;
};

// The point's method on one frame. The first frame of a point is timed per ray (`timing`, none:
// untimed), and so is the exact trace of its rays; later frames carry the first frame's costs
// (`first`).
FrameResult compute_frame(const vk::Context& ctx, const Point& p, const Frame& frame,
                          const SceneStage& scene, CaptureStage* capture, EnvmapStage* envmap,
                          StageCaches& caches, StageCounts& ran, const MarginalCostOptions* timing,
                          const FrameCosts* first) {
  FrameResult result;
  // Without ground truth the rays are still the frame's own, shared by the scene's points.
  TruthStage& truth = caches.get<TruthStage>(StageId::kRefraction, p, frame, ran, [&] {
    return build_truth_stage(scene, p, frame.eye, &ctx);
  });
  result.truth = &truth;
  const auto start = Clock::now();
  result.run = run_method(p, truth, capture, envmap, first ? nullptr : timing);
  if (!first && timing && !truth.exact_cost && scene.tracer)
    truth.exact_cost = exact_trace_cost(scene, truth, *timing);
  result.intersection_wall_ms = milliseconds_since(start);
  if (first)
    result.costs = *first;
  else if (timing)
    result.costs = {result.run.cost, truth.exact_cost};
  ++ran[StageId::kIntersection];
  if (!p.settings.metrics.ground_truth) return result;
  result.reference = &caches.get<ReferenceSet>(
      StageId::kReference, p, frame, ran, [&] { return build_reference_stage(scene, truth, p); });
  result.metrics =
      score_run(p, scene, truth, *result.reference, result.run, capture, envmap, result.costs);
  return result;
}

// The object where frame `frame` has it: the scene stage, or the scene moved by the frame's pose.
SceneStage& scene_of(const Point& p, const Frame& frame, StageCaches& caches, StageCounts& ran) {
  // The scene as loaded is the first frame's (motion and wobble start from it).
  SceneStage& base = caches.get<SceneStage>(StageId::kScene, p.scene_key, p, p.frames[0], ran,
                                            [&] { return build_scene_stage(p); });
  return caches.get<SceneStage>(StageId::kScene, p, frame, ran,
                                [&] { return moved_scene_stage(base, frame); });
}

// The point's record before its frames: its id, the code and device that computed it, and how
// it was timed.
nlohmann::json point_record_head(const vk::Context& ctx, const Point& p,
                                 const MarginalCostOptions* timing) {
  nlohmann::json out = {
      {"point", p.id},
      {"code_version", code_version()},
      {"provenance", {{"vulkan_device", ctx.driver_version()}, {"machine", machine()}}}};
  if (timing) out["timing"] = timing_record(*timing);
  return out;
}

// The impostor a frame's capture policy keeps (a capture or a cube map), or ssr's buffer of the
// frame's own eye, and what capturing it cost.
struct KeptCapture {
  CaptureStage* capture = nullptr;
  EnvmapStage* envmap = nullptr;
  double capture_ms = 0;
};

// Captured at the frame's capture_frame, of the object there.
KeptCapture kept_capture(const vk::Context& ctx, const Point& p, const Frame& frame,
                         StageCaches& caches, StageCounts& ran) {
  KeptCapture kept;
  if (!frame.key(StageId::kEyeBuffer).empty()) {
    const SceneStage& seen = scene_of(p, frame, caches, ran);
    kept.capture = &caches.get<CaptureStage>(StageId::kEyeBuffer, p, frame, ran, [&] {
      return build_eye_buffer_stage(ctx, seen, p, frame.eye);
    });
    kept.capture_ms = kept.capture->timing.wall_ms;
    return kept;
  }
  SceneStage& captured_scene = scene_of(p, p.frames[frame.capture_frame], caches, ran);
  if (!frame.key(StageId::kCapture).empty()) {
    kept.capture = &caches.get<CaptureStage>(StageId::kCapture, p, frame, ran, [&] {
      return build_capture_stage(ctx, captured_scene, p);
    });
    kept.capture_ms = kept.capture->timing.wall_ms;
  } else {
    kept.envmap = &caches.get<EnvmapStage>(StageId::kEnvmapCapture, p, frame, ran, [&] {
      return build_envmap_stage(ctx, captured_scene, p);
    });
    kept.capture_ms = kept.envmap->map->capture_ms();
  }
  return kept;
}

// Frame `f` of a point with several: its entry of "frames" and, with images, its reflection.
nlohmann::json frame_record(const Point& p, const Frame& frame, size_t f,
                            const nlohmann::json& metrics, double capture_ms,
                            const SceneStage& scene, const FrameResult& r,
                            const std::filesystem::path& dir) {
  nlohmann::json record =
      frame_json(frame, f, metrics, capture_ms, scene.bvh_ms, r.truth->trace_ms);
  if (r.metrics && p.settings.outputs.images)  // the sequence experiments/plot_results.py animates
    write_reflection_pngs(dir / "frames" / fmt::format("{:03d}", f), r.truth->rays.width,
                          r.truth->rays.height, r.metrics->image,
                          truth_image(view_of(p, scene, *r.truth, *r.reference)),
                          r.metrics->position_error);
  if (p.settings.impostor.capture_policy == CapturePolicy::kOnError)
    record["capture_motion_texels"] =
        frame.capture_motion_texels ? nlohmann::json(*frame.capture_motion_texels) : nullptr;
  return record;
}

// What only the point's first frame records: the exact trace's cost, the refraction's exits and,
// with ground truth, the reference and the images and ray records of `outcomes`.
void record_first_frame(const vk::Context& ctx, const Point& p, const SceneStage& scene,
                        const FrameResult& r, const std::vector<RayOutcome>& outcomes,
                        const std::filesystem::path& dir, nlohmann::json& out) {
  if (r.costs.exact) out["exact"] = exact_json(*r.costs.exact);
  if (r.truth->exit) {
    out["refraction"] = exit_agreement_json(*r.truth->exit);
    out["refraction"]["exact_ms"] = r.truth->exact_ms;
    out["refraction"]["exit_method_ms"] = r.truth->exit_method_ms;
    out["refraction"]["exit_capture_ms"] = r.truth->exit_capture_ms;
  }
  if (!r.metrics) return;
  out["reference"] =
      reference_json(*r.reference, p, hit_tolerance_world(p, *r.reference), scene.bounds.radius);
  if (!p.settings.outputs.images) return;
  ExrAttributes meta = exr_attributes(build_metadata());
  meta["occam.point_id"] = p.id;
  meta["occam.params"] = p.canonical;
  meta["occam.vulkan_device"] = ctx.device_name();
  write_images(dir, r.truth->rays, *r.metrics, view_of(p, scene, *r.truth, *r.reference), meta);
  write_ray_records(dir, r.truth->rays, r.truth->truth, outcomes, r.metrics->hit_object,
                    *r.reference, r.metrics->hidden_credit);
}

// Covered texels no pinhole at the impostor centre could store, and those a hit of `outcomes`
// used.
void add_silhouette_samples(const CaptureStage& capture, const std::vector<RayOutcome>& outcomes,
                            nlohmann::json& c) {
  size_t useful = 0;
  std::vector<uint8_t> touched(capture.impostor.image().size(), 0);
  for (const RayOutcome& o : outcomes)
    if (o.hit() && o.texel < touched.size()) touched[o.texel] = 1;
  for (size_t t = 0; t < touched.size(); ++t) useful += touched[t] && capture.silhouettes->mask[t];
  c["silhouette_samples"] = capture.silhouettes->count;
  c["silhouette_samples_useful"] = useful;
  c["silhouette_samples_per_1k_texels"] =
      1000.0 * double(capture.silhouettes->count) / double(capture.impostor.image().size());
}

// The point's capture columns: its first capture's costs and checks, over the first frame's rays.
nlohmann::json capture_json(const CaptureStage& capture, const std::vector<RayOutcome>& outcomes) {
  nlohmann::json c = {{"capture_ms", capture.timing.submit_ms},
                      {"capture_wall_ms", capture.timing.wall_ms},  // with culling, subdivision
                      {"subdivide_ms", capture.timing.subdivide_ms},
                      {"triangles_drawn", capture.timing.triangles_drawn},
                      {"triangles_dropped", capture.timing.triangles_dropped},
                      {"resolution_lost", capture.resolution_lost}};
  // The capture's whole cost spread over the rays it answers in a frame.
  c["capture_ns_per_ray"] =
      outcomes.empty() ? 0.0 : 1e6 * capture.timing.wall_ms / double(outcomes.size());
  if (capture.exact_ms) c["exact_ms"] = *capture.exact_ms;
  if (capture.raster_vs_exact) {
    c["raster_coverage_agreement"] = capture.raster_vs_exact->coverage_agreement;
    c["raster_depth_error_median"] = capture.raster_vs_exact->both_median;
    c["raster_depth_error_p99"] = capture.raster_vs_exact->both_p99;
  }
  if (capture.silhouettes) add_silhouette_samples(capture, outcomes, c);
  return c;
}

// A cube map's capture columns: its six faces' time, and spread over the rays of one frame.
nlohmann::json cube_capture_json(const EnvironmentMap& cube, size_t rays) {
  return {{"capture_ms", cube.capture_ms()},
          {"capture_wall_ms", cube.capture_ms()},
          {"capture_ns_per_ray", rays == 0 ? 0.0 : 1e6 * cube.capture_ms() / double(rays)}};
}

}  // namespace

MethodMetrics score_run(const Point& p, const SceneStage& scene, const TruthStage& truth,
                        const ReferenceSet& reference, const MethodRun& run,
                        const CaptureStage* capture, const EnvmapStage* envmap,
                        const FrameCosts& costs) {
  const ReferenceView ref = view_of(p, scene, truth, reference);
  const TexelSource texels =
      capture ? texel_source(capture->impostor.image()) : texel_source(*envmap->map);
  MethodMetrics m =
      evaluate(ref, std::string(method_name(p.settings.intersect.method)), run.outcomes, texels);
  set_timing(m, run, costs);
  return m;
}

nlohmann::json compute_point(const vk::Context& ctx, const Point& p, StageCaches& caches,
                             StageCounts& ran, const std::filesystem::path& dir,
                             const MarginalCostOptions* timing) {
  nlohmann::json out = point_record_head(ctx, p, timing);
  nlohmann::json frames = nlohmann::json::array();
  std::vector<RayOutcome> first_outcomes;   // the first frame's: silhouette samples used
  CaptureStage* first_capture = nullptr;    // the point's capture columns are the first capture's
  const EnvmapStage* first_cube = nullptr;  // or its cube map's
  FrameCosts first_costs;                   // the first frame's, which later frames carry
  const bool several = p.has_eye_path() || p.has_motion();
  for (size_t f = 0; f < p.frames.size(); ++f) {
    const Frame& frame = p.frames[f];
    const KeptCapture kept = kept_capture(ctx, p, frame, caches, ran);
    SceneStage& scene = scene_of(p, frame, caches, ran);
    FrameResult r = compute_frame(ctx, p, frame, scene, kept.capture, kept.envmap, caches, ran,
                                  timing, f == 0 ? nullptr : &first_costs);
    if (f == 0) first_costs = r.costs;
    nlohmann::json metrics = r.metrics ? to_json(*r.metrics) : run_json(r.run, r.costs);
    metrics["intersection_wall_ms"] = r.intersection_wall_ms;
    if (several)
      frames.push_back(frame_record(p, frame, f, metrics, kept.capture_ms, scene, r, dir));
    if (f != 0) continue;
    // The point's own metrics, images and ray records are its first frame's.
    first_capture = kept.capture;
    first_cube = kept.envmap;
    out["metrics"] = std::move(metrics);
    first_outcomes = std::move(r.run.outcomes);
    record_first_frame(ctx, p, scene, r, first_outcomes, dir, out);
  }
  const SceneStage& scene = scene_of(p, p.frames[0], caches, ran);
  if (p.has_eye_path())
    out["view"] = view_summary(p, frames,
                               glm::distance(scene.scene.reflectors[0].center, scene.bounds.center),
                               scene.bounds.radius);
  if (p.has_motion()) out["budget"] = budget_summary(p, frames);
  if (several) out["frames"] = std::move(frames);
  if (first_capture) out["capture"] = capture_json(*first_capture, first_outcomes);
  if (first_cube) out["capture"] = cube_capture_json(*first_cube->map, first_outcomes.size());
  return out;
}

}  // namespace occam
