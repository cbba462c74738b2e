#include "experiment/stages.h"

#include <algorithm>
#include <chrono>

#include <tbb/parallel_for.h>

#include <fmt/format.h>

#include "cameras/reference_pinhole.h"
#include "capture/exact_capture.h"
#include "experiment/refraction_stage.h"
#include "groundtruth/analytic_tracer.h"
#include "intersect/cpu_intersect.h"
#include "intersect/intersect_params.h"
#include "metrics/visibility.h"
#include "reflect/reflector_setup.h"
#include "scene/object_source.h"
#include "scene/wobble.h"

namespace occam {

namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

ShapeParams point_shape(const Point& p) {
  std::map<std::string, LocatedValue> values;
  for (const auto& [k, v] : p.params)
    if (k.rfind("shape.", 0) == 0) values[k.substr(6)] = {v, SourceLocation{k}};
  return ShapeParams(std::move(values));
}

std::unique_ptr<SceneStage> build_scene_stage(const Point& p) {
  auto s = std::make_unique<SceneStage>();
  const std::string object = p.text("scene.object");
  TriangleMesh mesh = load_object(object, SourceLocation{"scene.object"}, nullptr, point_shape(p));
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

namespace {

// The rays whose hits are the point's ground truth: reflected, bent once, or leaving the glass
// on the exact paths (what any exit method is measured against; no face map is captured).
SecondaryRays truth_rays(const Point& p, const Reflector& reflector, const Eye& eye, int resolution,
                         const EmbreeTracer& object) {
  if (p.text("scene.rays") != "refract")
    return make_secondary_rays(reflector, eye, resolution, SecondaryKind::kReflect);
  if (p.text("scene.exit") == "single" || reflector.shape == ReflectorShape::kPlane)
    return make_secondary_rays(reflector, eye, resolution, SecondaryKind::kRefract,
                               p.number("scene.eta"));
  return exact_exit_rays(trace_refraction_paths(reflector, eye, resolution,
                                                solid_refraction_params(p),
                                                [&](const Ray& r) { return object.trace(r); }))
      .rays;
}

}  // namespace

Eye aimed_eye(const Point& p, const Reflector& reflector, const glm::dvec3& position) {
  Eye eye;
  eye.position = position;
  eye.fov_y_deg = p.number("scene.eye_fov_y_deg");
  // Refracted rays look through the glass's centre; reflected ones at the specular point.
  eye.look_at = p.text("scene.rays") == "refract"
                    ? reflector.center
                    : specular_point(reflector, position, glm::dvec3(0.0));
  return eye;
}

void place_reflector_and_eye(const Point& p, Scene& scene) {
  scene.reflectors = {make_reflector(p.text("scene.reflector"),
                                     std::get<glm::dvec3>(p.at("scene.reflector_center")),
                                     p.number("scene.reflector_radius"))};
  scene.eye = aimed_eye(p, scene.reflectors[0], std::get<glm::dvec3>(p.at("scene.eye")));
}

double share_of_rays_hitting(const Point& p, const glm::dvec3& eye, const EmbreeTracer& object) {
  Scene scene;
  place_reflector_and_eye(p, scene);
  const SecondaryRays rays =
      truth_rays(p, scene.reflectors[0], aimed_eye(p, scene.reflectors[0], eye), 32, object);
  std::vector<Hit> hits(rays.rays.size());
  object.trace(rays.rays, hits);
  const auto hit = std::count_if(hits.begin(), hits.end(), [](const Hit& h) { return h.hit(); });
  return double(hit) / double(32 * 32);
}

std::unique_ptr<TruthStage> build_truth_stage(const SceneStage& s, const Point& p,
                                              const glm::dvec3& eye, const vk::Context* context) {
  auto t = std::make_unique<TruthStage>();
  const Reflector& reflector = s.scene.reflectors[0];
  const Eye framed = aimed_eye(p, reflector, eye);
  const int resolution = int(p.integer("scene.eye_resolution"));
  std::optional<RefractionStage> refraction;
  if (p.text("scene.rays") == "refract") {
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
  if (!p.flag("metrics.ground_truth")) return t;
  t->truth.resize(t->rays.rays.size());
  if (p.text("metrics.truth") == "embree") {
    const auto start = std::chrono::steady_clock::now();
    s.tracer->trace(t->rays.rays, t->truth);
    t->trace_ms = milliseconds_since(start);
    return t;
  }
  const std::vector<AnalyticPrimitive> shapes =
      analytic_shapes(p.text("scene.object"), point_shape(p));
  tbb::parallel_for(size_t(0), t->rays.rays.size(),
                    [&](size_t i) { t->truth[i] = trace_analytic(shapes, t->rays.rays[i]); });
  return t;
}

std::unique_ptr<ReferenceSet> build_reference_stage(const SceneStage& s, const TruthStage& t,
                                                    const Point& p) {
  ReferenceOptions options;
  options.resolution = int(p.integer("impostor.resolution"));
  options.band_px = int(p.integer("metrics.band_px"));
  options.depth_jump = p.number("metrics.band_depth_jump");
  return std::make_unique<ReferenceSet>(build_reference_set(
      s.scene, *s.tracer, s.bounds, s.scene.reflectors[0].center, t.rays, t.truth, options));
}

double hit_tolerance_world(const Point& p, const ReferenceSet& reference, double bounding_radius) {
  const double unit = p.text("metrics.hit_tolerance_unit") == "texels" ? reference.texel_footprint
                                                                       : bounding_radius;
  return p.number("metrics.hit_tolerance") * unit;
}

namespace {

// The point's impostor: its camera at the reflector's centre, with the point's keys of that
// camera ([camera.<name>]) over the placement's values.
ImpostorDescription point_impostor(const Point& p, const SceneStage& s) {
  ImpostorDescription d(
      p.text("impostor.camera"), s.bounds, ImpostorPlacement::at(s.scene.reflectors[0].center),
      int(p.integer("impostor.resolution")),
      p.text("impostor.capture") == "exact" ? CapturePath::kExact : CapturePath::kRaster);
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
  const std::vector<double> first = first_surface_from(*s.tracer, centre, samples);
  SilhouetteSamples sil;
  sil.mask.assign(image.size(), 0);
  for (size_t k = 0; k < samples.size(); ++k) {
    const bool hidden =
        blocked(first[k], glm::distance(samples[k], centre), kVisibilityEps * s.bounds.radius);
    sil.mask[texels[k]] = hidden;
    sil.count += hidden;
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
  // A raster capture is measured against Embree; an exact capture costs seconds for curved rays.
  if (description.capture == CapturePath::kRaster && p.flag("metrics.capture_error"))
    c->raster_vs_exact =
        compare(captured.image(), exact_capture(s.scene, *s.tracer, captured.camera_d()));
  c->gpu = std::make_unique<GpuIntersector>(context, captured.target());
  const auto* with_ref = dynamic_cast<const HasReferencePinhole<float>*>(&captured.camera_f());
  if (with_ref) {
    c->resolution_lost = with_ref->resolution_lost();
    c->silhouettes = silhouette_samples(captured, s);
  }
  return c;
}

std::unique_ptr<EnvmapStage> build_envmap_stage(const vk::Context& context, const SceneStage& s,
                                                const Point& p) {
  auto e = std::make_unique<EnvmapStage>();
  e->map = reflector_environment_map(context, s.scene, int(p.integer("impostor.resolution")));
  e->gpu = std::make_unique<GpuEnvironmentMap>(context, *e->map);
  return e;
}

MethodRun run_method(const Point& p, const TruthStage& t, CaptureStage* capture,
                     EnvmapStage* envmap) {
  MethodRun run;
  const std::span<const Ray> rays = t.rays.rays;
  run.outcomes.resize(rays.size());
  const Method method =
      parse_method(p.text("intersect.method"), SourceLocation{"intersect.method"});
  const bool gpu = p.text("intersect.device") == "vulkan";
  const IntersectParams params = intersect_params_from(
      [&](const std::string& name) -> const ParamValue& { return p.at("intersect." + name); });
  if (method == Method::kEnvmap) {
    if (gpu) {
      envmap->gpu->run(rays, run.outcomes);  // JIT
      run.time_ms = envmap->gpu->run(rays, run.outcomes).submit_ms;
    } else {
      run.time_ms = envmap->map->lookup(rays, run.outcomes);
    }
  } else {
    std::string why;
    if (!method_supports(method, capture->impostor.camera_f().caps(), &why))
      throw Error(SourceLocation{"intersect.method"}, why);
    if (gpu) {
      capture->gpu->run(method, params, rays, run.outcomes);  // JIT
      run.time_ms = capture->gpu->run(method, params, rays, run.outcomes).submit_ms;
    } else {
      run.time_ms = intersect_cpu(method, capture->impostor.target(), params, rays, run.outcomes);
    }
  }
  run.timer = gpu ? "vulkan submit-to-fence" : "cpu steady clock";
  return run;
}

}  // namespace occam
