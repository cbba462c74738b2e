#include "refract/image_space_exit.h"

#include <tbb/parallel_for.h>

namespace occam {

ExitRays image_space_exit_rays(const GlassSurface& glass, const Eye& eye, int resolution,
                               double index, int bounces_followed, const ExitEstimator& estimate) {
  enum class Kind : uint8_t { kNone, kRay, kTir };
  struct Exit {
    Kind kind = Kind::kNone;
    int bounces = 0;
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
    InsideRay inside{entry, *refract_direction(d, n_in, 1.0 / index), 0, n_in, d};  // no TIR in
    Exit& e = exits[i];
    while (true) {
      const std::optional<ExitEstimate> found = estimate(inside);
      if (!found) return;  // no exit found: no ray
      // The normal points out of the glass: the surface faces the ray with -normal.
      const std::optional<glm::dvec3> out =
          refract_direction(inside.direction, -found->normal, index);
      e.point = found->point;
      e.normal = found->normal;
      e.bounces = inside.bounce;
      if (out) {
        e.kind = Kind::kRay;
        e.direction = *out;
        return;
      }
      if (inside.bounce == bounces_followed) {
        e.kind = Kind::kTir;
        return;
      }
      inside.from = found->point;
      inside.direction = glm::normalize(glm::reflect(inside.direction, found->normal));
      ++inside.bounce;
    }
  });
  ExitRays result;
  result.rays.width = result.rays.height = resolution;
  result.bounces_followed = bounces_followed;
  for (size_t i = 0; i < exits.size(); ++i) {
    if (exits[i].kind == Kind::kTir) result.tir_pixels.push_back(uint32_t(i));
    if (exits[i].kind == Kind::kRay)
      append_exit_ray(result, uint32_t(i), exits[i].point, exits[i].normal, exits[i].direction,
                      exits[i].bounces);
  }
  return result;
}

}  // namespace occam
