#include "experiment/runner.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include <OpenEXR/OpenEXRConfig.h>
#include <assimp/version.h>
#include <fmt/format.h>
#include <sys/utsname.h>
#include <unistd.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "experiment/frame_summary.h"
#include "experiment/plan_file.h"
#include "experiment/point_state.h"
#include "experiment/refraction_stage.h"
#include "experiment/result_table.h"
#include "experiment/run_history.h"
#include "experiment/shard.h"
#include "experiment/stages.h"
#include "experiment/timing_record.h"
#include "io/atomic_file.h"
#include "metrics/metrics_json.h"
#include "metrics/ray_records.h"
#include "metrics/reflection_images.h"
#include "metrics/visibility.h"
#include "store/columns.h"
#include "store/store_layout.h"
#include "util/build_info.h"
#include "vk/context.h"

namespace occam {
namespace {

using Clock = std::chrono::steady_clock;

nlohmann::json library_versions() {
  return {{"embree", EmbreeTracer::version()},
          {"openexr", OPENEXR_VERSION_STRING},
          {"assimp",
           fmt::format("{}.{}.{}", aiGetVersionMajor(), aiGetVersionMinor(), aiGetVersionPatch())},
          {"glm", std::to_string(GLM_VERSION)},
          {"fmt", std::to_string(FMT_VERSION)},
          {"nlohmann_json", fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR,
                                        NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH)}};
}

// Now in UTC, as ISO 8601 to the second: sorts as it reads.
std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm t{};
  gmtime_r(&now, &t);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z", t.tm_year + 1900, t.tm_mon + 1,
                     t.tm_mday, t.tm_hour, t.tm_min, t.tm_sec);
}

std::string machine() {
  utsname u{};
  if (uname(&u) != 0) return "unknown";
  return fmt::format("{} {} {} ({} cores)", u.sysname, u.release, u.machine,
                     sysconf(_SC_NPROCESSORS_ONLN));
}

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

// One run's stage caches, keyed as in the plan.
struct Caches {
  std::map<std::string, std::unique_ptr<SceneStage>> scenes;
  std::map<std::string, std::unique_ptr<TruthStage>> truths;
  std::map<std::string, std::unique_ptr<ReferenceSet>> references;
  std::map<std::string, std::unique_ptr<CaptureStage>> captures;
  std::map<std::string, std::unique_ptr<EnvmapStage>> envmaps;
};

// A frame's costs per ray: its method's and the exact trace's on its rays.
struct FrameCosts {
  std::optional<MarginalCost> method, exact;
};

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

// One frame of an eye path or a motion: where its eye is, which capture answered it, what that
// capture cost at this frame (0 between captures), what the exact method cost, and its metrics.
nlohmann::json frame_json(const Frame& frame, size_t index, nlohmann::json metrics,
                          double capture_ms, const SceneStage& scene, const TruthStage& truth) {
  metrics["frame"] = index;
  metrics["eye"] = {frame.eye.x, frame.eye.y, frame.eye.z};
  metrics["eye_angle_deg"] = frame.angle_deg;
  metrics["eye_distance_ratio"] = frame.distance_ratio;
  metrics["capture_frame"] = frame.capture_frame;
  metrics["recaptured"] = frame.capture_frame == index;
  metrics["capture_ms"] = frame.capture_frame == index ? capture_ms : 0.0;
  metrics["frame_ms"] = frame_ms(metrics);
  metrics["exact_bvh_ms"] = scene.bvh_ms;
  metrics["exact_trace_ms"] = truth.trace_ms;
  return metrics;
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
                          Caches& caches, StageCounts& ran, const MarginalCostOptions* timing,
                          const FrameCosts* first) {
  FrameResult result;
  // Without ground truth the rays are still the frame's own, shared by the scene's points.
  auto& truth =
      caches.truths[!frame.truth_key.empty() ? frame.truth_key
                                             : p.scene_key + "/rays/" + value_json(frame.eye)];
  if (!truth) {
    truth = build_truth_stage(scene, p, frame.eye, &ctx);
    ran.ground_truths += !frame.truth_key.empty();
    ran.refractions += p.settings.scene.refracts();
  }
  result.truth = truth.get();
  const auto start = Clock::now();
  result.run = run_method(p, *truth, capture, envmap, first ? nullptr : timing);
  if (!first && timing && !truth->exact_cost && scene.tracer)
    truth->exact_cost = exact_trace_cost(scene, *truth, *timing);
  result.intersection_wall_ms =
      std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  if (first)
    result.costs = *first;
  else if (timing)
    result.costs = {result.run.cost, truth->exact_cost};
  ++ran.intersections;
  if (!p.settings.metrics.ground_truth) return result;
  auto& reference = caches.references[frame.reference_key];
  if (!reference) {
    reference = build_reference_stage(scene, *truth, p);
    ++ran.references;
  }
  result.reference = reference.get();
  const double r = scene.bounds.radius;
  const ReferenceView ref{
      truth->rays, truth->truth, scene.scene, *reference, r, hit_tolerance_world(p, *reference)};
  const TexelSource texels =
      capture ? texel_source(capture->impostor.image()) : texel_source(*envmap->map);
  MethodMetrics m = evaluate(ref, std::string(method_name(p.settings.intersect.method)),
                             result.run.outcomes, texels);
  set_timing(m, result.run, result.costs);
  result.metrics = std::move(m);
  return result;
}

// The object where frame `frame` has it: the scene stage, or the scene moved by the frame's pose.
SceneStage& scene_of(const Point& p, const Frame& frame, Caches& caches, StageCounts& ran) {
  auto& base = caches.scenes[p.scene_key];
  if (!base) {
    base = build_scene_stage(p);
    ++ran.scenes;
  }
  if (frame.scene_key.empty() || frame.scene_key == p.scene_key) return *base;
  auto& moved = caches.scenes[frame.scene_key];
  if (!moved) {
    moved = moved_scene_stage(*base, frame);
    ++ran.scenes;
  }
  return *moved;
}

nlohmann::json compute_point(const vk::Context& ctx, const Point& p, Caches& caches,
                             StageCounts& ran, const std::filesystem::path& dir,
                             const MarginalCostOptions* timing) {
  nlohmann::json out = {
      {"point", p.id},
      {"code_version", code_version()},
      {"provenance", {{"vulkan_device", ctx.driver_version()}, {"machine", machine()}}}};
  if (timing) out["timing"] = timing_record(*timing);
  nlohmann::json frames = nlohmann::json::array();
  std::vector<RayOutcome> first_outcomes;  // the first frame's: silhouette samples used
  CaptureStage* first_capture = nullptr;
  FrameCosts first_costs;  // the first frame's, which later frames carry
  const bool several = p.has_eye_path() || p.has_motion();
  for (size_t f = 0; f < p.frames.size(); ++f) {
    const Frame& frame = p.frames[f];
    // The impostor its capture policy keeps: captured at capture_frame, of the object there.
    SceneStage& captured_scene = scene_of(p, p.frames[frame.capture_frame], caches, ran);
    CaptureStage* capture = nullptr;
    EnvmapStage* envmap = nullptr;
    double capture_ms = 0;
    if (!frame.capture_key.empty()) {
      auto& c = caches.captures[frame.capture_key];
      if (!c) {
        c = build_capture_stage(ctx, captured_scene, p);
        ++ran.captures;
      }
      capture = c.get();
      capture_ms = capture->timing.wall_ms;
    } else {
      auto& e = caches.envmaps[frame.envmap_key];
      if (!e) {
        e = build_envmap_stage(ctx, captured_scene, p);
        ++ran.envmap_captures;
      }
      envmap = e.get();
      capture_ms = envmap->map->capture_ms();
    }
    SceneStage& scene = scene_of(p, frame, caches, ran);
    FrameResult r = compute_frame(ctx, p, frame, scene, capture, envmap, caches, ran, timing,
                                  f == 0 ? nullptr : &first_costs);
    if (f == 0) first_costs = r.costs;
    nlohmann::json metrics = r.metrics ? to_json(*r.metrics) : run_json(r.run, r.costs);
    metrics["intersection_wall_ms"] = r.intersection_wall_ms;
    if (several) frames.push_back(frame_json(frame, f, metrics, capture_ms, scene, *r.truth));
    if (several && r.metrics && p.settings.outputs.images) {
      // The sequence a person looks at (experiments/plot_results.py animates it).
      const double radius = scene.bounds.radius;
      const ReferenceView ref{r.truth->rays, r.truth->truth, scene.scene,
                              *r.reference,  radius,         hit_tolerance_world(p, *r.reference)};
      write_reflection_pngs(dir / "frames" / fmt::format("{:03d}", f), r.truth->rays.width,
                            r.truth->rays.height, r.metrics->image, truth_image(ref),
                            r.metrics->position_error);
    }
    if (several && p.settings.impostor.capture_policy == CapturePolicy::kOnError)
      frames.back()["capture_motion_texels"] =
          frame.capture_motion_texels ? nlohmann::json(*frame.capture_motion_texels) : nullptr;
    if (f != 0) continue;
    // The point's own metrics, images and ray records are its first frame's.
    first_capture = capture;
    out["metrics"] = std::move(metrics);
    if (r.costs.exact) out["exact"] = exact_json(*r.costs.exact);
    if (r.truth->exit) {
      out["refraction"] = exit_agreement_json(*r.truth->exit);
      out["refraction"]["exact_ms"] = r.truth->exact_ms;
      out["refraction"]["exit_method_ms"] = r.truth->exit_method_ms;
      out["refraction"]["exit_capture_ms"] = r.truth->exit_capture_ms;
    }
    first_outcomes = std::move(r.run.outcomes);
    if (!r.metrics) continue;
    const double radius = scene.bounds.radius;
    out["reference"] =
        reference_json(*r.reference, p, hit_tolerance_world(p, *r.reference), radius);
    if (p.settings.outputs.images) {
      ExrAttributes meta = exr_attributes(build_metadata());
      meta["occam.point_id"] = p.id;
      meta["occam.params"] = p.canonical;
      meta["occam.vulkan_device"] = ctx.device_name();
      const ReferenceView ref{r.truth->rays, r.truth->truth, scene.scene,
                              *r.reference,  radius,         hit_tolerance_world(p, *r.reference)};
      write_images(dir, r.truth->rays, *r.metrics, ref, meta);
      write_ray_records(dir, r.truth->rays, r.truth->truth, first_outcomes, r.metrics->hit_object,
                        *r.reference, r.metrics->hidden_credit);
    }
  }
  const SceneStage& scene = scene_of(p, p.frames[0], caches, ran);
  if (p.has_eye_path())
    out["view"] = view_summary(p, frames,
                               glm::distance(scene.scene.reflectors[0].center, scene.bounds.center),
                               scene.bounds.radius);
  if (p.has_motion()) out["budget"] = budget_summary(p, frames);
  if (several) out["frames"] = std::move(frames);
  CaptureStage* capture = first_capture;  // the point's capture columns are the first capture's
  if (capture) {
    nlohmann::json c = {{"capture_ms", capture->timing.submit_ms},
                        {"capture_wall_ms", capture->timing.wall_ms},  // with culling, subdivision
                        {"subdivide_ms", capture->timing.subdivide_ms},
                        {"triangles_drawn", capture->timing.triangles_drawn},
                        {"triangles_dropped", capture->timing.triangles_dropped},
                        {"resolution_lost", capture->resolution_lost}};
    // The capture's whole cost spread over the rays it answers in a frame.
    c["capture_ns_per_ray"] = first_outcomes.empty()
                                  ? 0.0
                                  : 1e6 * capture->timing.wall_ms / double(first_outcomes.size());
    if (capture->exact_ms) c["exact_ms"] = *capture->exact_ms;
    if (capture->raster_vs_exact) {
      c["raster_coverage_agreement"] = capture->raster_vs_exact->coverage_agreement;
      c["raster_depth_error_median"] = capture->raster_vs_exact->both_median;
      c["raster_depth_error_p99"] = capture->raster_vs_exact->both_p99;
    }
    if (capture->silhouettes) {
      size_t useful = 0;
      std::vector<uint8_t> touched(capture->impostor.image().size(), 0);
      for (const RayOutcome& o : first_outcomes)
        if (o.hit() && o.texel < touched.size()) touched[o.texel] = 1;
      for (size_t t = 0; t < touched.size(); ++t)
        useful += touched[t] && capture->silhouettes->mask[t];
      c["silhouette_samples"] = capture->silhouettes->count;
      c["silhouette_samples_useful"] = useful;
      c["silhouette_samples_per_1k_texels"] =
          1000.0 * double(capture->silhouettes->count) / double(capture->impostor.image().size());
    }
    out["capture"] = c;
  }
  return out;
}

std::filesystem::path experiment_dir(const Descriptor& d, const RunOptions& options) {
  return options.results_root / checked_experiment_name(d.name, SourceLocation{d.file});
}

// The devices the plan's finished points were computed on, from their own records: what a run
// that computed nothing reports.
std::string devices_of(const std::filesystem::path& dir, const Plan& plan) {
  std::set<std::string> devices;
  for (const Point& p : plan.points) {
    std::ifstream in(store::point_dir(dir, p.id) / store::kMetricsFile);
    const nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
    if (m.is_object() && m.contains("provenance") && m["provenance"].contains("vulkan_device"))
      devices.insert(m["provenance"]["vulkan_device"].get<std::string>());
  }
  if (devices.empty()) return "not recorded by the points (computed before they kept it)";
  std::string joined;
  for (const std::string& d : devices) joined += (joined.empty() ? "" : "; ") + d;
  return joined;
}

}  // namespace

std::string code_version() {
  // The sources' own hash, not a revision: a point is skipped only when the code that would
  // compute it again is exactly the code that did.
  return std::string(OCCAM_VERSION) + "+" + source_stamp().substr(0, 16);
}

store::Locks lock_run(const Descriptor& d, const RunOptions& options) {
  const std::filesystem::path dir = experiment_dir(d, options);
  const store::LockWait wait = options.wait ? store::LockWait::kWait : store::LockWait::kRefuse;
  const std::string hint =
      "pass --wait to start once it is free, or write elsewhere (--results, or another "
      "experiment.name)";
  if (!options.shard) return store::lock_whole_run(dir, wait, hint);
  std::filesystem::path shard_lock = manifest_path(options.shard);
  return store::lock_shard_run(dir, shard_lock.replace_extension(".lock"), wait, hint);
}

RunSummary run_experiment(const Descriptor& d, const Plan& whole, const RunOptions& options) {
  const Plan plan = options.shard ? shard_plan(whole, *options.shard) : whole;
  RunSummary summary;
  summary.points = plan.points.size();
  summary.dir = experiment_dir(d, options);
  store::check_schema_version(summary.dir);  // before anything is written there
  const store::Locks own = options.held ? store::Locks{} : lock_run(d, options);
  std::filesystem::create_directories(summary.dir);
  {
    // Sibling shards write the same plan, each while it holds the experiment's files.
    const store::Locks files =
        options.shard ? store::lock_experiment_files(summary.dir, store::LockWait::kWait, "")
                      : store::Locks{};
    write_plan_file(summary.dir, whole);  // what status, merge and a resubmission compare against
    record_plan(summary.dir, d, whole);   // kept when a later run replaces plan.json
  }
  const std::string started = utc_now();
  const std::string version = code_version();
  const bool terminal = isatty(STDOUT_FILENO);
  std::unique_ptr<vk::Context> context;
  Caches caches;
  const auto start = Clock::now();
  size_t done = 0;
  for (const Point& p : plan.points) {
    ++done;
    const std::filesystem::path dir = store::point_dir(summary.dir, p.id);
    const MarginalCostOptions* timing = options.timing ? &*options.timing : nullptr;
    if (!options.force && point_finished(dir, version, timing)) {
      ++summary.skipped;
      continue;
    }
    if (!context) context = std::make_unique<vk::Context>();
    const auto t0 = Clock::now();
    nlohmann::json params = nlohmann::json::parse(p.canonical);
    write_text_atomically(dir / store::kParamsFile, params.dump(2) + "\n");
    try {
      nlohmann::json result = compute_point(*context, p, caches, summary.ran, dir, timing);
      if (!p.warnings.empty()) result[column::kWarnings.name] = p.warnings;
      std::error_code ignored;
      std::filesystem::remove(dir / store::kErrorFile, ignored);
      result["provenance"]["finished"] = utc_now();
      write_text_atomically(dir / store::kMetricsFile, result.dump(2) + "\n");
      ++summary.computed;
    } catch (const std::exception& e) {
      ++summary.failed;
      write_text_atomically(dir / store::kErrorFile,
                            nlohmann::json{{"point", p.id}, {"error", e.what()}}.dump(2) + "\n");
      fmt::print(stderr, "{}point {} failed: {}\n", terminal ? "\n" : "", p.id, e.what());
      if (options.fail_fast) throw;
    }
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const double eta =
        elapsed / double(summary.computed + summary.failed) * double(plan.points.size() - done);
    const std::string line =
        fmt::format("[{}/{}] {} {} {} ({:.1f} s, ETA {:.0f} s)", done, plan.points.size(), p.id,
                    p.settings.impostor.camera, method_name(p.settings.intersect.method),
                    std::chrono::duration<double>(Clock::now() - t0).count(), eta);
    if (terminal)
      fmt::print("\r{:<100}", line);
    else
      fmt::print("{}\n", line);
    std::fflush(stdout);
  }
  if (terminal) fmt::print("\n");

  if (!options.shard) write_result_tables(summary.dir, plan);  // shards leave them to merge
  const nlohmann::json manifest = {
      {store::kSchemaVersionKey, store::kSchemaVersion},
      {"experiment", d.name},
      {"descriptor_file", d.file},
      {"descriptor", d.text},
      {"code_version", version},
      {"git_revision", git_revision()},
      {"compiler", compiler_version()},
      {"vulkan_device", context ? context->driver_version() : devices_of(summary.dir, plan)},
      {"libraries", library_versions()},
      {"machine", machine()},
      {"points", summary.points},
      {"computed", summary.computed},
      {"skipped", summary.skipped},
      {"failed", summary.failed},
      {"stage_runs",
       {{"scene", summary.ran.scenes},
        {"ground_truth", summary.ran.ground_truths},
        {"refraction", summary.ran.refractions},
        {"reference", summary.ran.references},
        {"capture", summary.ran.captures},
        {"envmap_capture", summary.ran.envmap_captures},
        {"intersection", summary.ran.intersections}}}};
  write_text_atomically(summary.dir / manifest_path(options.shard), manifest.dump(2) + "\n");
  record_run(summary.dir, whole,
             {{"started", started},
              {"finished", utc_now()},
              {"descriptor_file", d.file},
              {"code_version", version},
              {"vulkan_device", context ? nlohmann::json(context->driver_version()) : nullptr},
              {"machine", machine()},
              {"shard", options.shard ? nlohmann::json(to_string(*options.shard)) : nullptr},
              {"points", summary.points},
              {"computed", summary.computed},
              {"skipped", summary.skipped},
              {"failed", summary.failed}});
  return summary;
}

}  // namespace occam
