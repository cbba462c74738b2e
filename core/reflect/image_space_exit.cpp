#include "reflect/image_space_exit.h"

#include <tbb/parallel_for.h>

namespace occam {

ExitRays image_space_exit_rays(const GlassSurface& glass, const BackFaceMap& map, const Eye& eye,
                               int resolution, double index, const ExitEstimator& estimate) {
  enum class Kind : uint8_t { kNone, kRay, kTir };
  struct Exit {
    Kind kind = Kind::kNone;
    glm::dvec3 point{0.0}, normal{0.0}, direction{0.0};
  };
  const auto camera = eye_camera(eye, resolution);
  std::vector<Exit> exits(size_t(resolution) * size_t(resolution));
  tbb::parallel_for(size_t(0), exits.size(), [&](size_t i) {
    const Ray ray = eye_pixel_ray(*camera, uint32_t(i));
    const glm::dvec3 o = ray.origin, d = ray.direction;
    const std::optional<GlassHit> in = glass.hit(Ray{o, d});
    if (!in) return;
    const glm::dvec3 entry = o + in->t * d;
    const glm::dvec3 n_in = glm::dot(in->normal, d) < 0 ? in->normal : -in->normal;
    const glm::dvec3 inside = *refract_direction(d, n_in, 1.0 / index);  // no TIR on entry
    const std::optional<ExitEstimate> found = estimate(entry, n_in, d, inside);
    if (!found || !map.image.covered(found->texel)) return;  // no exit found: no ray
    const glm::dvec3 n_out = glm::normalize(glm::dvec3(glm::vec3(map.image.normal[found->texel])));
    // n_out points out of the glass, along the ray: the surface faces the ray with -n_out.
    const std::optional<glm::dvec3> out = refract_direction(inside, -n_out, index);
    exits[i].point = found->point;
    exits[i].normal = n_out;
    if (!out) {
      exits[i].kind = Kind::kTir;
      return;
    }
    exits[i].kind = Kind::kRay;
    exits[i].direction = *out;
  });
  ExitRays result;
  result.rays.width = result.rays.height = resolution;
  for (size_t i = 0; i < exits.size(); ++i) {
    if (exits[i].kind == Kind::kTir) result.tir_pixels.push_back(uint32_t(i));
    if (exits[i].kind == Kind::kRay)
      append_exit_ray(result.rays, uint32_t(i), exits[i].point, exits[i].normal,
                      exits[i].direction);
  }
  return result;
}

}  // namespace occam
