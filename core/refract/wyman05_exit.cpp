#include "refract/wyman05_exit.h"

#include <algorithm>
#include <cmath>

#include "refract/image_space_exit.h"

namespace occam {
namespace {

// The back-face point on the map's ray through the texel under `p`, at the depth the texel
// holds, with its normal; none off the map or where it holds no glass.
std::optional<ExitEstimate> back_face_under(const GlassFaceMap& map, const glm::dvec3& p) {
  const auto ip = map.camera_d().project(p);
  if (!ip) return std::nullopt;
  const int x = int(std::floor(ip->pixel.x)), y = int(std::floor(ip->pixel.y));
  if (x < 0 || y < 0 || x >= map.image().width || y >= map.image().height) return std::nullopt;
  const uint32_t texel = uint32_t(y * map.image().width + x);
  if (!map.image().covered(texel)) return std::nullopt;
  const auto back = map.camera_d().unproject(ip->pixel, double(map.image().depth[texel]));
  if (!back) return std::nullopt;
  return ExitEstimate{*back, glm::normalize(glm::dvec3(glm::vec3(map.image().normal[texel])))};
}

}  // namespace

ExitRays wyman05_exit_rays(const GlassSurface& glass, const GlassFaceMap& back, const Eye& eye,
                           int resolution, double index) {
  return image_space_exit_rays(
      glass, eye, resolution, index, 0, [&](const InsideRay& r) -> std::optional<ExitEstimate> {
        const std::optional<ExitEstimate> behind = back_face_under(back, r.from);
        if (!behind) return std::nullopt;
        const double d_v = glm::distance(behind->point, r.from);
        const double gap = 1e-5 * std::max(1.0, glm::length(r.from));
        const std::optional<GlassHit> across = glass.hit(Ray{r.from, -r.n_in, gap});
        if (!across) return std::nullopt;
        const double d_n = across->t;
        const double i = std::acos(std::clamp(-glm::dot(r.view, r.n_in), -1.0, 1.0));
        const double refracted = std::acos(std::clamp(-glm::dot(r.direction, r.n_in), -1.0, 1.0));
        const double w = i > 1e-9 ? refracted / i : 1.0 / index;  // r / i tends to 1 / index
        const glm::dvec3 point = r.from + (w * d_v + (1.0 - w) * d_n) * r.direction;
        const std::optional<ExitEstimate> exit = back_face_under(back, point);
        if (!exit) return std::nullopt;
        return ExitEstimate{point, exit->normal};
      });
}

}  // namespace occam
