#include "experiment/run/refraction_stage.h"

#include <chrono>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/plan/point_glass.h"
#include "reflect/reflector_setup.h"

#include "refract/back_search_exit.h"
#include "refract/glass_face_raster.h"
#include "refract/tir_k_exit.h"
#include "refract/wyman05_exit.h"
#include "util/stopwatch.h"

namespace occam {
std::vector<std::unique_ptr<GlassFaceMap>> capture_face_maps(const Point& p, ExitMethod method,
                                                             const Reflector& glass,
                                                             const GlassSurface& surface,
                                                             const Eye& eye,
                                                             const vk::Context* context) {
  const SceneSettings& scene = p.settings.scene;
  const int resolution = scene.back_face_resolution;
  const std::string& camera = scene.face_map_camera;
  // back_search and wyman05 read the back faces; tir_k every face of its spans.
  const int layers = method == ExitMethod::kTirK ? 2 * scene.face_layer_pairs : 2;
  // The point's keys of that camera (planning keeps them: SceneSettings::reads_face_maps).
  ParamSet camera_params(SourceLocation{"scene.face_map_camera"});
  const std::string prefix = camera + ".";
  for (const auto& [key, value] : p.params)
    if (key.rfind(prefix, 0) == 0) camera_params.set(key.substr(prefix.size()), value);
  std::vector<std::unique_ptr<GlassFaceMap>> maps;
  if (scene.face_map_capture == CapturePath::kRaster) {
    if (!context) throw Error("raster face maps need a Vulkan context");
    maps =
        raster_glass_faces(*context, glass_mesh(glass, point_smooth_glass(p)), glass_bounds(glass),
                           eye.position, resolution, layers, camera, camera_params);
  } else {
    for (int layer = method == ExitMethod::kTirK ? 0 : kBackFaces; layer < layers; ++layer)
      maps.push_back(capture_glass_faces(surface, glass_bounds(glass), eye.position, resolution,
                                         layer, camera, camera_params));
  }
  if (method != ExitMethod::kTirK && maps.size() == 2) maps.erase(maps.begin());
  return maps;
}

RefractionStage build_refraction_stage(const Point& p, const Reflector& glass, const Eye& eye,
                                       const EmbreeTracer& object, int resolution,
                                       const vk::Context* context) {
  RefractionStage s;
  const ExitMethod method = p.settings.scene.exit;
  auto start = std::chrono::steady_clock::now();
  if (method == ExitMethod::kSingle) {
    s.exit.rays =
        make_secondary_rays(glass, eye, resolution, SecondaryKind::kRefract, p.settings.scene.eta);
    s.exit.bounces.assign(s.exit.rays.rays.size(), 0);  // bent once, reflected never
    s.method_ms = milliseconds_since(start);
  }
  if (glass.shape == ReflectorShape::kPlane) return s;  // planning refuses an exact plane
  const SolidRefractionParams params = solid_refraction_params(p);
  const auto surface = point_glass(p, glass);
  start = std::chrono::steady_clock::now();
  s.exact = trace_refraction_paths(*surface, glass_bounds(glass), eye, resolution, params,
                                   [&](const Ray& r) { return object.trace(r); });
  s.exact_ms = milliseconds_since(start);
  if (method == ExitMethod::kExact) {
    start = std::chrono::steady_clock::now();
    s.exit = exact_exit_rays(*s.exact);
    s.method_ms = s.exact_ms + milliseconds_since(start);
  }
  if (method == ExitMethod::kBackSearch || method == ExitMethod::kWyman05 ||
      method == ExitMethod::kTirK) {
    start = std::chrono::steady_clock::now();
    const auto maps = capture_face_maps(p, method, glass, *surface, eye, context);
    s.method_capture_ms = milliseconds_since(start);
    start = std::chrono::steady_clock::now();
    if (method == ExitMethod::kBackSearch) {
      s.exit = back_search_exit_rays(*surface, *maps[0], eye, resolution, params.index);
    } else if (method == ExitMethod::kWyman05) {
      s.exit = wyman05_exit_rays(*surface, *maps[0], eye, resolution, params.index);
    } else {
      std::vector<const GlassFaceMap*> layers;
      for (const auto& m : maps) layers.push_back(m.get());
      s.exit = tir_k_exit_rays(*surface, layers, eye, resolution, params.index, params.max_bounces);
    }
    s.method_ms = milliseconds_since(start);
  }
  return s;
}

nlohmann::json exit_agreement_json(const ExitAgreement& a) {
  nlohmann::json bands = nlohmann::json::array();
  for (const ImpactBand& b : a.bands)
    bands.push_back({{"impact_lo", b.lo},
                     {"impact_hi", b.hi},
                     {"glass_pixels", b.glass_pixels},
                     {"compared", b.compared},
                     {"tir_truth", b.tir_truth},
                     {"tir_method", b.tir_method},
                     {"tir_agree", b.tir_agree},
                     {"exit_point_p50", b.exit_point_p50},
                     {"exit_point_p99", b.exit_point_p99},
                     {"exit_dir_rad_p50", b.exit_dir_p50},
                     {"exit_dir_rad_p99", b.exit_dir_p99}});
  return {{"truth", a.truth},
          {"impact_max", a.impact_max},
          {"impact_bands", std::move(bands)},
          {"glass_pixels", a.glass_pixels},
          {"method_rays", a.method_rays},
          {"compared", a.compared},
          {"exit_point_p50", a.exit_point_p50},
          {"exit_point_p99", a.exit_point_p99},
          {"exit_dir_rad_p50", a.exit_dir_p50},
          {"exit_dir_rad_p99", a.exit_dir_p99},
          {"tir_truth", a.tir_truth},
          {"tir_method", a.tir_method},
          {"tir_agree", a.tir_agree},
          {"no_ray", a.no_ray},
          {"bounce_compared", a.bounce_compared},
          {"bounce_agree", a.bounce_agree},
          {"final_hit_agree", a.hit_agree},
          {"final_hit_disagree", a.hit_disagree},
          {"final_hit_p50", a.final_hit_p50},
          {"final_hit_p99", a.final_hit_p99}};
}

}  // namespace occam
