#include "jobs/compare_job.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cameras/registry.h"
#include "capture/raster_capture.h"
#include "experiment/spec/metric_lengths.h"
#include "groundtruth/embree_tracer.h"
#include "impostor/camera_attributes.h"
#include "impostor/impostor.h"
#include "intersect/cpu_intersect.h"
#include "intersect/environment_map.h"
#include "intersect/gpu_intersect.h"
#include "io/atomic_file.h"
#include "io/exr.h"
#include "io/png.h"
#include "metrics/impostor_compare.h"
#include "metrics/metrics_json.h"
#include "metrics/reflection_images.h"
#include "reflect/reflector_setup.h"
#include "scene/object_source.h"
#include "util/build_info.h"
#include "vk/context.h"

namespace occam {

std::vector<Method> compare_methods() {
  std::vector<Method> methods;
  for (Method m : kAllMethods)
    if (m != Method::kSsr) methods.push_back(m);
  return methods;
}
namespace {

TwinAgreement twin_agreement(Method m, std::span<const RayOutcome> gpu,
                             std::span<const RayOutcome> cpu) {
  TwinAgreement a;
  a.method = std::string(method_name(m));
  size_t same = 0;
  std::vector<double> diffs;
  for (size_t i = 0; i < gpu.size(); ++i) {
    same += gpu[i].hit() == cpu[i].hit();
    if (gpu[i].hit() && cpu[i].hit())
      diffs.push_back(glm::distance(gpu[i].position, cpu[i].position));
  }
  a.hit_agreement = gpu.empty() ? 1.0 : double(same) / double(gpu.size());
  a.hit_disagreements = gpu.size() - same;
  a.max_position_diff = diffs.empty() ? 0.0 : *std::max_element(diffs.begin(), diffs.end());
  a.p999_position_diff = quantile(diffs, 0.999);
  return a;
}

// The ground truth's reflection image, and each GPU method's with its error image.
void write_compare_images(const CompareJob& job, const Impostor& impostor, const ReferenceView& ref,
                          const CompareResult& result) {
  ExrAttributes meta = exr_attributes(build_metadata());
  meta["occam.mesh"] = job.mesh;
  meta.merge(camera_attributes(find_camera(job.camera), impostor.camera_params()));
  const std::filesystem::path out = job.out_dir;
  const int w = ref.rays.width, h = ref.rays.height;
  write_reflection_images(out / "truth", w, h, truth_image(ref), nullptr, meta);
  for (const MethodMetrics& g : result.gpu) {
    meta["occam.method"] = g.method;
    const std::filesystem::path stem = out / ("reflection_" + g.method);
    write_reflection_images(stem, w, h, g.image, &g.position_error, meta,
                            stem.string() + ".error.png", 0.1f);
  }
}

// table.md's opening: the scene and impostor in a sentence, and the head of the methods' table.
std::string compare_table_intro(const CompareJob& job, const Impostor& impostor,
                                const CompareResult& result) {
  return fmt::format(
      "{} secondary rays from a {} reflector, {} hit the object in the ground truth ({} in the "
      "impostor's silhouette "
      "band, {} hidden from the impostor camera). Impostor: {} {}x{}, {} capture {:.2f} ms "
      "({}).\n\n"
      "| method | timer | coverage | band | hidden | false hits | wrong surface | pos. err all "
      "rays | p95 | pos. err hits | p95 | PSNR dB | steps mean | p95 | cells mean | p95 | ns/ray "
      "|\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      result.rays,
      job.reflector.shape == ReflectorShape::kSphere  ? "sphere"
      : job.reflector.shape == ReflectorShape::kPlane ? "plane"
                                                      : "mesh",
      result.truth_hits, result.band_truth_hits, result.hidden_truth_hits, job.camera,
      impostor.camera_f().width(), impostor.camera_f().height(),
      job.exact_impostor ? "exact" : "raster", result.capture_ms,
      job.exact_impostor ? "Embree trace" : "submit to fence");
}

// The comparison's three records of every method, GPU then CPU: a table row, a CSV line and JSON.
struct MethodRecords {
  std::string md, csv;
  nlohmann::json json = nlohmann::json::array();
};

MethodRecords method_records(const CompareResult& result) {
  MethodRecords r;
  r.csv =
      "method,timer,coverage,band_coverage,hidden_coverage,false_hit_rate,wrong_surface_rate,"
      "position_error_all_mean,position_error_all_p95,position_error_mean,position_error_p95,"
      "image_psnr_db,steps_mean,steps_p95,cells_mean,cells_p95,ns_per_ray\n";
  // An error of no rays is undefined: a dash in the table, an empty cell in the CSV.
  const auto shown = [](const std::optional<double>& e) {
    return e ? fmt::format("{:.4f}", *e) : std::string("—");
  };
  const auto written = [](const std::optional<double>& e) {
    return e ? fmt::format("{}", *e) : std::string();
  };
  for (const auto* list : {&result.gpu, &result.cpu})
    for (const MethodMetrics& m : *list) {
      r.md += fmt::format(
          "| {} | {} | {:.2f}% | {:.2f}% | {:.2f}% | {:.2f}% | {:.2f}% | {} | {} | {} | {} | "
          "{:.1f} | {:.1f} | {:.0f} | {:.1f} | {:.0f} | {:.1f} |\n",
          m.method, m.timer, 100 * m.coverage, 100 * m.band_coverage, 100 * m.hidden_coverage,
          100 * m.false_hit_rate, 100 * m.wrong_surface_rate, shown(m.position_error_all_mean),
          shown(m.position_error_all_p95), shown(m.position_error_mean),
          shown(m.position_error_p95), m.image_psnr_db, m.steps_mean, m.steps_p95, m.cells_mean,
          m.cells_p95, m.ns_per_ray);
      r.csv += fmt::format(
          "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", m.method, m.timer, m.coverage,
          m.band_coverage, m.hidden_coverage, m.false_hit_rate, m.wrong_surface_rate,
          written(m.position_error_all_mean), written(m.position_error_all_p95),
          written(m.position_error_mean), written(m.position_error_p95), m.image_psnr_db,
          m.steps_mean, m.steps_p95, m.cells_mean, m.cells_p95, m.ns_per_ray);
      r.json.push_back(to_json(m));
    }
  return r;
}

// The CPU and GPU twins' agreement: table.md's second table and its JSON.
std::string twin_table(const CompareResult& result, nlohmann::json& twins) {
  std::string md =
      "\n| method | CPU/GPU same hit or miss | max position difference (bounding radii) | p99.9 "
      "|\n|---|---|---|---|\n";
  for (const TwinAgreement& t : result.twins) {
    md += fmt::format("| {} | {:.3f}% | {:.2e} | {:.2e} |\n", t.method, 100 * t.hit_agreement,
                      t.max_position_diff, t.p999_position_diff);
    twins.push_back({{"method", t.method},
                     {"hit_agreement", t.hit_agreement},
                     {"max_position_diff", t.max_position_diff},
                     {"p999_position_diff", t.p999_position_diff}});
  }
  return md;
}

// The reflection images, table.md, table.csv and metrics.json of a finished comparison.
void write_compare_outputs(const vk::Context& context, const CompareJob& job,
                           const Impostor& impostor, const ReferenceView& ref,
                           CompareResult& result) {
  write_compare_images(job, impostor, ref, result);
  const MethodRecords methods = method_records(result);
  nlohmann::json twins = nlohmann::json::array();
  const std::string md =
      compare_table_intro(job, impostor, result) + methods.md + twin_table(result, twins);
  const std::filesystem::path out = job.out_dir;
  result.table_md = out / "table.md";
  result.table_csv = out / "table.csv";
  result.metrics_json = out / "metrics.json";
  write_text_atomically(result.table_md, md);
  write_text_atomically(result.table_csv, methods.csv);
  const nlohmann::json doc = {{"methods", methods.json},
                              {"twins", twins},
                              {"rays", result.rays},
                              {"truth_hits", result.truth_hits},
                              {"capture_ms", result.capture_ms},
                              {"envmap_capture_ms", result.envmap_capture_ms},
                              {"vulkan_device", context.device_name()},
                              {"git_revision", git_revision()}};
  write_text_atomically(result.metrics_json, doc.dump(2) + "\n");
}

// What every method of a comparison runs on: the rays and their reference, the impostor and its
// GPU intersector, and the cube map that the cube-map methods capture on first use.
struct CompareBench {
  CompareBench(const vk::Context& c, const CompareJob& j, const Scene& s, const ReferenceView& r,
               const Impostor& i)
      : context(c),
        job(j),
        scene(s),
        ref(r),
        gpu(c, i.target()),
        impostor(i),
        impostor_texels(texel_source(i.image())),
        gpu_out(r.rays.rays.size()),
        cpu_out(r.rays.rays.size()) {}

  const vk::Context& context;
  const CompareJob& job;
  const Scene& scene;
  const ReferenceView& ref;
  std::unique_ptr<EnvironmentMap> envmap;
  std::unique_ptr<GpuEnvironmentMap> gpu_envmap;
  GpuIntersector gpu;
  const Impostor& impostor;
  const TexelSource impostor_texels;
  std::vector<RayOutcome> gpu_out, cpu_out;
};

// Method `m` on the GPU and on the CPU, into the bench's outcomes, each run once first (JIT).
// The texels the answers read: the impostor's, or the cube-map methods' own cube map.
TexelSource answer_twins(Method m, CompareBench& b, GpuRunTiming& gpu_timing, double& cpu_ms,
                         CompareResult& result) {
  const std::vector<Ray>& rays = b.ref.rays.rays;
  if (!answers_from_cube(m)) {
    b.gpu.run(m, b.job.params, rays, b.gpu_out);  // JIT
    gpu_timing = b.gpu.run(m, b.job.params, rays, b.gpu_out);
    cpu_ms = intersect_cpu(m, b.impostor.target(), b.job.params, rays, b.cpu_out);
    return b.impostor_texels;
  }
  if (!b.envmap) {
    b.envmap = reflector_environment_map(b.context, b.scene, b.job.impostor_resolution);
    b.gpu_envmap = std::make_unique<GpuEnvironmentMap>(b.context, *b.envmap);
    b.gpu_envmap->run(rays, b.gpu_out);  // JIT
    result.envmap_capture_ms = b.envmap->capture_ms();
  }
  // The cube-map methods at their defaults: the probe at the reflector's centre.
  const CubeQuery query = cube_query(m, {}, b.scene.bounding_sphere(), b.scene.bounds());
  gpu_timing = b.gpu_envmap->run(rays, b.gpu_out, query);
  cpu_ms = b.envmap->lookup(rays, b.cpu_out, query);
  return texel_source(*b.envmap);
}

// Method `m`'s GPU and CPU twins scored, and how far they agree.
void compare_method(Method m, CompareBench& b, CompareResult& result) {
  GpuRunTiming gpu_timing;
  double cpu_ms = 0;
  const TexelSource texels = answer_twins(m, b, gpu_timing, cpu_ms, result);
  MethodMetrics g = evaluate(b.ref, std::string(method_name(m)), b.gpu_out, texels);
  g.timer = "vulkan submit-to-fence";
  g.time_ms = gpu_timing.submit_ms;
  MethodMetrics c = evaluate(b.ref, std::string(method_name(m)), b.cpu_out, texels);
  c.timer = "cpu steady clock";
  c.time_ms = cpu_ms;
  const size_t rays = b.ref.rays.rays.size();
  for (MethodMetrics* mm : {&g, &c})
    mm->ns_per_ray = rays == 0 ? 0 : 1e6 * mm->time_ms / double(rays);
  result.twins.push_back(twin_agreement(m, b.gpu_out, b.cpu_out));
  result.gpu.push_back(std::move(g));
  result.cpu.push_back(std::move(c));
}

}  // namespace

Scene compare_scene(const CompareJob& job) {
  Scene scene;
  TriangleMesh mesh = load_object(job.mesh, SourceLocation{"--mesh"});
  scene.objects.push_back({job.mesh, std::move(mesh), glm::vec3(0.8f, 0.75f, 0.6f)});
  scene.reflectors.push_back(job.reflector);
  scene.eye = job.eye;
  scene.eye.look_at = specular_point(job.reflector, job.eye.position, glm::dvec3(0.0));
  return scene;
}

CompareResult run_compare_job(const vk::Context& context, const CompareJob& job) {
  const SourceLocation camera_where{"--camera"};
  find_camera(job.camera, camera_where);  // an unknown name fails before any work
  const Scene scene = compare_scene(job);
  const BoundingSphere bounds = scene.bounding_sphere();
  CompareResult result;
  const EmbreeTracer tracer(scene);
  ImpostorDescription description(
      job.camera, bounds, ImpostorPlacement::at(scene.reflectors[0].center),
      job.impostor_resolution, job.exact_impostor ? CapturePath::kExact : CapturePath::kRaster);
  description.camera_params = job.camera_params;
  description.camera_where = camera_where;
  CaptureTiming capture_timing;
  const Impostor impostor =
      capture_impostor(description, scene, {&context, &tracer}, &capture_timing);
  result.capture_ms = capture_timing.submit_ms;

  const SecondaryRays rays =
      make_secondary_rays(scene.reflectors[0], scene.eye, job.eye_resolution, job.kind);
  std::vector<Hit> truth(rays.rays.size());
  tracer.trace(rays.rays, truth);
  const MetricsSettings metrics;  // the experiment defaults (experiment/spec/point_settings.h)
  const glm::dvec3& centre = scene.reflectors[0].center;
  const ReferenceSet reference =
      build_reference_set(scene, tracer, bounds, centre, rays, truth,
                          reference_options(metrics, centre, bounds, job.impostor_resolution));
  const ReferenceView ref{
      rays,      truth,         scene,
      reference, bounds.radius, hit_tolerance_world(metrics, reference, job.impostor_resolution)};
  result.rays = rays.rays.size();

  CompareBench bench(context, job, scene, ref, impostor);
  for (Method m : job.methods)
    if (m == Method::kSsr)
      throw Error(SourceLocation{"--methods"},
                  "ssr searches the eye's own buffer, which occam compare does not capture; "
                  "expected the other methods, or ssr in an experiment descriptor (occam run)");
  for (Method m : job.methods)
    if (method_supports(m, impostor.camera_f().caps()))  // the others: in the note of the table
      compare_method(m, bench, result);
  if (!result.gpu.empty()) {
    result.truth_hits = result.gpu[0].truth_hits;
    result.hidden_truth_hits = result.gpu[0].hidden_truth_hits;
    result.band_truth_hits = result.gpu[0].band_truth_hits;
  }

  write_compare_outputs(context, job, impostor, ref, result);
  return result;
}

}  // namespace occam
