#include "jobs/render_job.h"

#include <chrono>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cameras/registry.h"
#include "capture/exact_capture.h"
#include "groundtruth/embree_tracer.h"
#include "impostor/camera_attributes.h"
#include "impostor/impostor.h"
#include "io/atomic_file.h"
#include "io/impostor_io.h"
#include "io/png.h"
#include "scene/mesh_import.h"
#include "util/build_info.h"
#include "util/stopwatch.h"
#include "vk/context.h"

namespace occam {
namespace {

// The two captures as EXR and PNG previews, and their relative depth error as a PNG.
void write_render_images(const vk::Context& context, const RenderJob& job, const Impostor& impostor,
                         const ImpostorImage& exact, RenderResult& result) {
  ExrAttributes meta = exr_attributes(build_metadata());
  meta["occam.mesh"] = job.mesh;
  meta.merge(
      camera_attributes(find_camera(job.camera, job.camera_where), impostor.camera_params()));
  add_view_attributes(impostor.camera_d(), meta);
  meta["occam.vulkan_device"] = context.driver_version();
  const std::filesystem::path out = job.out_dir;
  result.raster_exr = out / "raster.exr";
  result.exact_exr = out / "exact.exr";
  meta["occam.capture"] = "raster";
  write_impostor_exr(result.raster_exr, impostor.image(), meta);
  meta["occam.capture"] = "exact (embree)";
  write_impostor_exr(result.exact_exr, exact, meta);
  write_impostor_previews(out / "raster", impostor.image());
  write_impostor_previews(out / "exact", exact);
  // Error map: relative depth error on a log scale from 1e-7 to 1e-2.
  std::vector<float> log_error(exact.size(), std::numeric_limits<float>::quiet_NaN());
  for (size_t i = 0; i < exact.size(); ++i)
    if (impostor.image().covered(i) && exact.covered(i))
      log_error[i] = std::log10(std::max(1e-7f, result.agreement.relative_error[i]));
  write_png_false_colour(out / "depth_error.png", exact.width, exact.height, log_error, -7.0f,
                         -2.0f);
}

// metrics.json: how the two captures agree and what each cost.
void write_render_metrics(const vk::Context& context, const RenderJob& job, RenderResult& result) {
  const ImpostorAgreement& a = result.agreement;
  nlohmann::json metrics = {
      {"mesh", job.mesh},
      {"camera", job.camera},
      {"width", result.width},
      {"height", result.height},
      {"triangles", result.triangles},
      {"raster_covered", a.covered},
      {"exact_covered", a.reference_covered},
      {"coverage_agreement", a.coverage_agreement},
      {"same_triangle_fraction",
       a.both_covered ? double(a.same_triangle) / double(a.both_covered) : 1.0},
      {"depth_rel_error_same_triangle_median", a.same_triangle_median},
      {"depth_rel_error_same_triangle_max", a.same_triangle_max},
      {"depth_rel_error_median", a.both_median},
      {"depth_rel_error_p99", a.both_p99},
      {"depth_rel_error_max", a.both_max},
      {"raster_capture_ms", result.raster_capture_ms},
      {"raster_wall_ms", result.raster_wall_ms},
      {"subdivide_ms", result.subdivide_ms},
      {"triangles_drawn", result.triangles_drawn},
      {"triangles_dropped", result.triangles_dropped},
      {"embree_build_ms", result.embree_build_ms},
      {"exact_capture_ms", result.exact_ms},
      {"vulkan_device", context.device_name()},
      {"git_revision", git_revision()},
  };
  result.metrics_json = job.out_dir / "metrics.json";
  write_text_atomically(result.metrics_json, metrics.dump(2) + "\n");
}

}  // namespace

RenderResult run_render_job(const vk::Context& context, const RenderJob& job) {
  find_camera(job.camera, job.camera_where);  // an unknown name fails before any work
  Scene scene;
  scene.objects.push_back({job.mesh, load_mesh(job.mesh), glm::vec3(0.8f, 0.75f, 0.6f)});

  RenderResult result;
  result.triangles = scene.triangle_count();
  CaptureTiming timing;
  ImpostorDescription description(job.camera, scene.bounding_sphere(),
                                  ImpostorPlacement::toward(job.view_from), job.resolution);
  description.camera_params = job.camera_params;  // the user's values win over the placement's
  description.camera_where = job.camera_where;
  const Impostor impostor = capture_impostor(description, scene, {&context}, &timing);
  const ImpostorImage& rastered = impostor.image();
  result.width = rastered.width;
  result.height = rastered.height;
  result.raster_capture_ms = timing.submit_ms;
  result.raster_wall_ms = timing.wall_ms;
  result.triangles_drawn = timing.triangles_drawn;
  result.triangles_dropped = timing.triangles_dropped;
  result.subdivide_ms = timing.subdivide_ms;

  auto t0 = std::chrono::steady_clock::now();
  const EmbreeTracer tracer(scene);
  result.embree_build_ms = milliseconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const ImpostorImage exact = exact_capture(scene, tracer, impostor.camera_d());
  result.exact_ms = milliseconds_since(t0);
  result.agreement = compare(rastered, exact);

  write_render_images(context, job, impostor, exact, result);
  write_render_metrics(context, job, result);
  return result;
}

std::string summarize(const RenderResult& r) {
  const ImpostorAgreement& a = r.agreement;
  return fmt::format(
      "{} triangles, {}x{} texels: raster covers {}, Embree covers {}\n"
      "coverage agreement {:.3f}%; same triangle on {:.2f}% of texels covered by both\n"
      "relative depth error, same triangle: median {:.2e}, max {:.2e}; all: median {:.2e}, p99 "
      "{:.2e}\n"
      "raster capture {:.2f} ms (submit to fence; {:.1f} ms with upload and readback); Embree BVH "
      "{:.1f} ms, "
      "exact capture {:.1f} ms\n{} triangles drawn ({} dropped at projection singularities), "
      "subdivision {:.1f} ms",
      r.triangles, r.width, r.height, a.covered, a.reference_covered, 100.0 * a.coverage_agreement,
      a.both_covered ? 100.0 * double(a.same_triangle) / double(a.both_covered) : 100.0,
      a.same_triangle_median, a.same_triangle_max, a.both_median, a.both_p99, r.raster_capture_ms,
      r.raster_wall_ms, r.embree_build_ms, r.exact_ms, r.triangles_drawn, r.triangles_dropped,
      r.subdivide_ms);
}

}  // namespace occam
