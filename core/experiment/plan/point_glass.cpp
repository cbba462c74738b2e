#include "experiment/plan/point_glass.h"

#include "reflect/reflector_setup.h"
#include "refract/refraction_rays.h"

namespace occam {

SolidRefractionParams solid_refraction_params(const Point& p) {
  SolidRefractionParams params;
  params.index = 1.0 / p.settings.scene.eta;
  params.max_bounces = p.settings.scene.max_bounces;
  return params;
}

std::optional<AnalyticPrimitive> point_smooth_glass(const Point& p) {
  const SceneSettings& scene = p.settings.scene;
  if (p.settings.metrics.truth != Truth::kAnalytic) return std::nullopt;
  return smooth_reflector(scene.reflector, scene.reflector_center, scene.reflector_radius);
}

std::unique_ptr<GlassSurface> point_glass(const Point& p, const Reflector& glass) {
  return glass_of(glass, point_smooth_glass(p));
}

}  // namespace occam
