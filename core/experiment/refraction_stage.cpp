#include "experiment/refraction_stage.h"

#include <chrono>

#include <nlohmann/json.hpp>

#include "reflect/back_search_exit.h"
#include "reflect/tir_k_exit.h"
#include "reflect/wyman05_exit.h"

namespace occam {
namespace {

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace

RefractionStage build_refraction_stage(const Point& p, const Reflector& glass, const Eye& eye,
                                       const EmbreeTracer& object, int resolution) {
  RefractionStage s;
  const ExitMethod method = parse_exit_method(p.text("scene.exit"), SourceLocation{"scene.exit"});
  const double eta = p.number("scene.eta");
  auto start = std::chrono::steady_clock::now();
  if (method == ExitMethod::kSingle) {
    s.exit.rays = make_secondary_rays(glass, eye, resolution, SecondaryKind::kRefract, eta);
    s.exit.bounces.assign(s.exit.rays.rays.size(), 0);  // bent once, reflected never
    s.method_ms = ms_since(start);
  }
  if (glass.shape == ReflectorShape::kPlane) return s;  // planning refuses an exact plane
  SolidRefractionParams params;
  params.index = 1.0 / eta;
  params.max_bounces = int(p.integer("scene.max_bounces"));
  start = std::chrono::steady_clock::now();
  s.exact = trace_refraction_paths(glass, eye, resolution, params,
                                   [&](const Ray& r) { return object.trace(r); });
  s.exact_ms = ms_since(start);
  if (method == ExitMethod::kExact) {
    start = std::chrono::steady_clock::now();
    s.exit = exact_exit_rays(*s.exact);
    s.method_ms = s.exact_ms + ms_since(start);
  }
  if (method == ExitMethod::kBackSearch || method == ExitMethod::kWyman05 ||
      method == ExitMethod::kTirK) {
    start = std::chrono::steady_clock::now();
    const auto surface = glass_of(glass);
    const int map_resolution = int(p.integer("scene.back_face_resolution"));
    const auto capture = [&](int layer) {
      return capture_glass_faces(*surface, glass_bounds(glass), eye.position, map_resolution,
                                 layer);
    };
    // back_search and wyman05 read the back faces; tir_k every face of its spans.
    std::vector<std::unique_ptr<GlassFaceMap>> maps;
    if (method == ExitMethod::kTirK)
      for (int layer = 0; layer < 2 * int(p.integer("scene.face_layer_pairs")); ++layer)
        maps.push_back(capture(layer));
    else
      maps.push_back(capture(kBackFaces));
    s.method_capture_ms = ms_since(start);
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
    s.method_ms = ms_since(start);
  }
  return s;
}

nlohmann::json exit_agreement_json(const ExitAgreement& a) {
  return {{"glass_pixels", a.glass_pixels},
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
