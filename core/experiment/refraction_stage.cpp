#include "experiment/refraction_stage.h"

#include <nlohmann/json.hpp>

namespace occam {

RefractionStage build_refraction_stage(const Point& p, const Scene& scene,
                                       const EmbreeTracer& object, int resolution) {
  RefractionStage s;
  const Reflector& glass = scene.reflectors.at(0);
  const ExitMethod method = parse_exit_method(p.text("scene.exit"), SourceLocation{"scene.exit"});
  const double eta = p.number("scene.eta");
  if (method == ExitMethod::kSingle)
    s.exit.rays = make_secondary_rays(glass, scene.eye, resolution, SecondaryKind::kRefract, eta);
  if (glass.shape == ReflectorShape::kPlane) return s;  // planning refuses an exact plane
  SolidRefractionParams params;
  params.index = 1.0 / eta;
  params.max_bounces = int(p.integer("scene.max_bounces"));
  s.exact = trace_refraction_paths(glass, scene.eye, resolution, params,
                                   [&](const Ray& r) { return object.trace(r); });
  if (method == ExitMethod::kExact) s.exit = exact_exit_rays(*s.exact);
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
          {"final_hit_agree", a.hit_agree},
          {"final_hit_disagree", a.hit_disagree},
          {"final_hit_p50", a.final_hit_p50},
          {"final_hit_p99", a.final_hit_p99}};
}

}  // namespace occam
