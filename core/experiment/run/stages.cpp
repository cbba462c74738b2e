#include "experiment/run/stages.h"

#include <algorithm>
#include <chrono>

#include <tbb/parallel_for.h>

#include <fmt/format.h>

#include "cameras/reference_pinhole.h"
#include "capture/exact_capture.h"
#include "experiment/run/refraction_stage.h"
#include "experiment/spec/metric_lengths.h"
#include "groundtruth/analytic_tracer.h"
#include "impostor/eye_buffer.h"
#include "intersect/cpu_intersect.h"
#include "intersect/intersect_params.h"
#include "metrics/visibility.h"
#include "reflect/reflector_setup.h"
#include "scene/object_source.h"
#include "scene/wobble.h"
#include "util/stopwatch.h"

namespace occam {

ShapeParams point_shape(const Point& p) {
  std::map<std::string, LocatedValue> values;
  for (const auto& [k, v] : p.params)
    if (k.rfind("shape.", 0) == 0) values[k.substr(6)] = {v, SourceLocation{k}};
  return ShapeParams(std::move(values));
}

std::unique_ptr<SceneStage> build_scene_stage(const Point& p) {
  auto s = std::make_unique<SceneStage>();
  const std::string& object = p.settings.scene.object;
  TriangleMesh mesh = load_object(object, SourceLocation{"scene.object"}, nullptr, point_shape(p),
                                  p.settings.scene.import_memory);
  s->scene.objects.push_back({object, std::move(mesh), glm::vec3(0.8f, 0.75f, 0.6f)});
  place_reflector_and_eye(p, s->scene);
  s->bounds = s->scene.bounding_sphere();
  const auto start = std::chrono::steady_clock::now();
  s->tracer = std::make_unique<EmbreeTracer>(s->scene);
  s->bvh_ms = milliseconds_since(start);
  return s;
}

std::unique_ptr<SceneStage> moved_scene_stage(const SceneStage& base, const Frame& frame) {
  auto s = std::make_unique<SceneStage>();
  s->scene = base.scene;
  for (SceneObject& o : s->scene.objects) {
    if (frame.wobble_frame != 0)
      o.mesh = wobbled(o.mesh, vertex_normals(o.mesh), frame.wobble, frame.wobble_frame);
    o.mesh.transform(frame.pose);
  }
  s->bounds = s->scene.bounding_sphere();
  const auto start = std::chrono::steady_clock::now();
  s->tracer = std::make_unique<EmbreeTracer>(s->scene);
  s->bvh_ms = milliseconds_since(start);
  return s;
}

std::unique_ptr<TruthStage> build_truth_stage(const SceneStage& s, const Point& p,
                                              const glm::dvec3& eye, const vk::Context* context) {
  auto t = std::make_unique<TruthStage>();
  const Reflector& reflector = s.scene.reflectors[0];
  const Eye framed = aimed_eye(p, reflector, eye);
  const int resolution = p.settings.scene.eye_resolution;
  std::optional<RefractionStage> refraction;
  if (p.settings.scene.refracts()) {
    refraction = build_refraction_stage(p, reflector, framed, *s.tracer, resolution, context);
    t->exact_ms = refraction->exact_ms;
    t->exit_method_ms = refraction->method_ms;
    t->exit_capture_ms = refraction->method_capture_ms;
    t->rays = refraction->exit.rays;
  } else {
    t->rays = make_secondary_rays(reflector, framed, resolution, SecondaryKind::kReflect);
  }
  if (refraction && refraction->exact) {  // the final hit against the exact path's, by Embree
    std::vector<Hit> hits(t->rays.rays.size());
    s.tracer->trace(t->rays.rays, hits);
    t->exit = compare_exits(refraction->exit, hits, *refraction->exact);
  }
  if (!p.settings.metrics.ground_truth) return t;
  t->truth.resize(t->rays.rays.size());
  const std::vector<AnalyticPrimitive> shapes =
      analytic_shapes(p.settings.scene.object, point_shape(p));
  // An object with no closed form (behind analytic glass: planning allows no other) by Embree.
  if (p.settings.metrics.truth == Truth::kEmbree || shapes.empty()) {
    const auto start = std::chrono::steady_clock::now();
    s.tracer->trace(t->rays.rays, t->truth);
    t->trace_ms = milliseconds_since(start);
    return t;
  }
  tbb::parallel_for(size_t(0), t->rays.rays.size(),
                    [&](size_t i) { t->truth[i] = trace_analytic(shapes, t->rays.rays[i]); });
  return t;
}

std::unique_ptr<ReferenceSet> build_reference_stage(const SceneStage& s, const TruthStage& t,
                                                    const Point& p) {
  const glm::dvec3& centre = s.scene.reflectors[0].center;
  const ReferenceOptions options =
      reference_options(p.settings.metrics, centre, s.bounds, p.settings.impostor.resolution);
  return std::make_unique<ReferenceSet>(
      build_reference_set(s.scene, *s.tracer, s.bounds, centre, t.rays, t.truth, options));
}

double hit_tolerance_world(const Point& p, const ReferenceSet& reference) {
  return hit_tolerance_world(p.settings.metrics, reference, p.settings.impostor.resolution);
}

namespace {

// The point's impostor: its camera at the reflector's centre, with the point's keys of that
// camera ([camera.<name>]) over the placement's values.
ImpostorDescription point_impostor(const Point& p, const SceneStage& s) {
  const ImpostorSettings& impostor = p.settings.impostor;
  ImpostorDescription d(impostor.camera, s.bounds,
                        ImpostorPlacement::at(s.scene.reflectors[0].center), impostor.resolution,
                        impostor.capture);
  const std::string prefix = d.camera + ".";
  for (const auto& [k, v] : p.params)
    if (k.rfind(prefix, 0) == 0) d.camera_params.set(k.substr(prefix.size()), v, SourceLocation{k});
  return d;
}

// Which samples of the impostor can a pinhole at the same centre not see? Those hidden from it.
SilhouetteSamples silhouette_samples(const Impostor& impostor, const SceneStage& s) {
  const ImpostorImage& image = impostor.image();
  const glm::dvec3 centre = s.scene.reflectors[0].center;
  std::vector<glm::dvec3> samples;
  std::vector<size_t> texels;
  for (size_t t = 0; t < image.size(); ++t) {
    if (!image.covered(t)) continue;
    const glm::dvec2 pixel(double(t % size_t(image.width)) + 0.5,
                           double(t / size_t(image.width)) + 0.5);
    if (const auto x = impostor.camera_d().unproject(pixel, image.depth[t])) {
      samples.push_back(*x);
      texels.push_back(t);
    }
  }
  const Visibility seen =
      visibility_from(*s.tracer, centre, samples, kVisibilityEps * s.bounds.radius);
  SilhouetteSamples sil;
  sil.mask.assign(image.size(), 0);
  for (size_t k = 0; k < samples.size(); ++k) {
    sil.mask[texels[k]] = seen.hidden[k];
    sil.count += seen.hidden[k];
  }
  return sil;
}

}  // namespace

std::unique_ptr<CaptureStage> build_capture_stage(const vk::Context& context, const SceneStage& s,
                                                  const Point& p) {
  const ImpostorDescription description = point_impostor(p, s);
  CaptureTiming timing;
  Impostor impostor = capture_impostor(description, s.scene, {&context, s.tracer.get()}, &timing);
  auto c = std::make_unique<CaptureStage>(CaptureStage{std::move(impostor), timing});
  const Impostor& captured = c->impostor;
  // A raster capture is measured against Embree (an exact capture's own time is timing.wall_ms).
  if (description.capture == CapturePath::kRaster && p.settings.metrics.capture_error) {
    const auto start = std::chrono::steady_clock::now();
    const ImpostorImage exact = exact_capture(s.scene, *s.tracer, captured.camera_d());
    c->exact_ms = milliseconds_since(start);
    c->raster_vs_exact = compare(captured.image(), exact);
  }
  c->gpu = std::make_unique<GpuIntersector>(context, captured.target());
  const auto* with_ref = dynamic_cast<const HasReferencePinhole<float>*>(&captured.camera_f());
  if (with_ref) {
    c->resolution_lost = with_ref->resolution_lost();
    c->silhouettes = silhouette_samples(captured, s);
  }
  return c;
}

std::unique_ptr<CaptureStage> build_eye_buffer_stage(const vk::Context& context,
                                                     const SceneStage& s, const Point& p,
                                                     const glm::dvec3& eye) {
  const Eye framed = aimed_eye(p, s.scene.reflectors[0], eye);
  CaptureTiming timing;
  Impostor buffer = capture_eye_buffer(s.scene, framed, int(p.settings.scene.eye_resolution),
                                       s.bounds, {&context, s.tracer.get()}, &timing);
  auto c = std::make_unique<CaptureStage>(CaptureStage{std::move(buffer), timing});
  c->gpu = std::make_unique<GpuIntersector>(context, c->impostor.target());
  return c;
}

std::unique_ptr<EnvmapStage> build_envmap_stage(const vk::Context& context, const SceneStage& s,
                                                const Point& p) {
  auto e = std::make_unique<EnvmapStage>();
  e->map = reflector_environment_map(context, s.scene, p.settings.impostor.resolution,
                                     p.settings.intersect.probe.probe_offset);
  e->gpu = std::make_unique<GpuEnvironmentMap>(context, *e->map);
  e->object_sphere = s.scene.bounding_sphere();
  e->object_box = s.scene.bounds();
  return e;
}

MethodRun run_method(const Point& p, const TruthStage& t, CaptureStage* capture,
                     EnvmapStage* envmap, const MarginalCostOptions* timing) {
  MethodRun run;
  const std::span<const Ray> rays = t.rays.rays;
  run.outcomes.resize(rays.size());
  const Method method = p.settings.intersect.method;
  const bool gpu = p.settings.intersect.device == Device::kVulkan;
  const IntersectParams& params = p.settings.intersect.knobs;
  const bool cube = answers_from_cube(method);
  if (!cube) {
    std::string why;
    if (!method_supports(method, capture->impostor.camera_f().caps(), &why))
      throw Error(SourceLocation{"intersect.method"}, why);
  }
  const CubeQuery query = cube ? cube_query(method, p.settings.intersect.probe,
                                            envmap->object_sphere, envmap->object_box)
                               : CubeQuery{};
  // One call of the method on `batch`, timed by its own timer (milliseconds).
  const auto answer = [&](std::span<const Ray> batch, std::span<RayOutcome> out) -> double {
    if (cube)
      return gpu ? envmap->gpu->run(batch, out, query).submit_ms
                 : envmap->map->lookup(batch, out, query);
    const Method search = searched_as(method);  // ssr's buffer is a pinhole
    return gpu ? capture->gpu->run(search, params, batch, out).submit_ms
               : intersect_cpu(search, capture->impostor.target(), params, batch, out);
  };
  answer(rays, run.outcomes);  // the kernel's JIT, the first touch of the impostor
  run.timer = gpu ? "vulkan submit-to-fence" : "cpu steady clock";
  if (timing) {
    std::vector<RayOutcome> out;
    run.cost = marginal_cost_of(
        rays,
        [&](std::span<const Ray> batch) {
          out.resize(batch.size());
          return answer(batch, out);
        },
        *timing);
    // The timed batches grew the device's buffers past the point's rays; the cached stage
    // keeps only what its frames need.
    if (gpu && cube) envmap->gpu->shrink_batch_buffers(rays.size());
    if (gpu && !cube) capture->gpu->shrink_batch_buffers(rays.size());
  }
  // One call on the point's rays: the marginal cost's first where it answered them whole.
  run.time_ms =
      run.cost && run.cost->one_copy_ms ? *run.cost->one_copy_ms : answer(rays, run.outcomes);
  return run;
}

MarginalCost exact_trace_cost(const SceneStage& s, const TruthStage& t,
                              const MarginalCostOptions& timing) {
  std::vector<Hit> hits;
  return marginal_cost_of(
      t.rays.rays,
      [&](std::span<const Ray> batch) {
        hits.resize(batch.size());
        const auto start = std::chrono::steady_clock::now();
        s.tracer->trace(batch, hits);
        return milliseconds_since(start);
      },
      timing);
}

}  // namespace occam
