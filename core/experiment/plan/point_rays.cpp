#include "experiment/plan/point_rays.h"

#include <algorithm>

#include "experiment/plan/point_glass.h"
#include "reflect/reflector_setup.h"
#include "refract/refraction_rays.h"
#include "refract/solid_refraction.h"

namespace occam {

// What any exit method is measured against: no face map is captured.
SecondaryRays truth_rays(const Point& p, const Reflector& reflector, const Eye& eye, int resolution,
                         const EmbreeTracer& object) {
  const SceneSettings& scene = p.settings.scene;
  if (!scene.refracts())
    return make_secondary_rays(reflector, eye, resolution, SecondaryKind::kReflect);
  if (scene.exit == ExitMethod::kSingle || reflector.shape == ReflectorShape::kPlane)
    return make_secondary_rays(reflector, eye, resolution, SecondaryKind::kRefract, scene.eta);
  return exact_exit_rays(trace_refraction_paths(*point_glass(p, reflector), glass_bounds(reflector),
                                                eye, resolution, solid_refraction_params(p),
                                                [&](const Ray& r) { return object.trace(r); }))
      .rays;
}

Eye aimed_eye(const Point& p, const Reflector& reflector, const glm::dvec3& position) {
  Eye eye;
  eye.position = position;
  eye.fov_y_deg = p.settings.scene.eye_fov_y_deg;
  // Refracted rays look through the glass's centre; reflected ones at the specular point.
  eye.look_at = p.settings.scene.refracts() ? reflector.center
                                            : specular_point(reflector, position, glm::dvec3(0.0));
  return eye;
}

void place_reflector_and_eye(const Point& p, Scene& scene) {
  const SceneSettings& s = p.settings.scene;
  scene.reflectors = {make_reflector(s.reflector, s.reflector_center, s.reflector_radius)};
  scene.eye = aimed_eye(p, scene.reflectors[0], s.eye);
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

}  // namespace occam
