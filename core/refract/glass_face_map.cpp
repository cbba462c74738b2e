#include "refract/glass_face_map.h"

#include <tbb/parallel_for.h>

#include <fmt/format.h>

#include "capture/ray_chords.h"
#include "util/error.h"

namespace occam {

ImpostorDescription glass_face_description(std::string_view camera, const BoundingSphere& bounds,
                                           const glm::dvec3& eye, int resolution,
                                           const ParamSet& camera_params) {
  ImpostorDescription d(std::string(camera), bounds, ImpostorPlacement::at(eye), resolution);
  d.camera_params = camera_params;
  return d;
}

BoundingSphere glass_face_search_bounds(const BoundingSphere& bounds) {
  return {bounds.center, 1.1 * bounds.radius};
}

std::unique_ptr<GlassFaceMap> capture_glass_faces(const GlassSurface& glass,
                                                  const BoundingSphere& bounds,
                                                  const glm::dvec3& eye, int resolution, int layer,
                                                  std::string_view camera,
                                                  const ParamSet& camera_params) {
  if (layer < 0) throw Error(fmt::format("glass face layer {} (expected >= 0)", layer));
  ImpostorCameras cameras = place_impostor_cameras(
      glass_face_description(camera, bounds, eye, resolution, camera_params));
  const Camera<double>& camera_d = *cameras.d;
  ImpostorImage image(camera_d.width(), camera_d.height());
  // Crossings up to `layer`, and the exit after it when it enters.
  const int wanted = layer + 1 + (layer % 2 == 0 ? 1 : 0);
  tbb::parallel_for(size_t(0), image.size(), [&](size_t t) {
    const glm::dvec2 pixel(double(t % size_t(image.width)) + 0.5,
                           double(t / size_t(image.width)) + 0.5);
    int crossings = 0;
    double held_depth = 0.0;
    glm::dvec3 held_normal(0.0);
    for (const RaySegment<double>& seg : traceable_pieces(camera_d, pixel, 256)) {
      // t in units of depth: the segment's direction advances one unit of depth.
      const Ray piece{seg.at(seg.depth_begin), seg.per_depth, 0.0, seg.depth_end - seg.depth_begin};
      const double gap = 1e-6 * std::max(piece.t_max, 1e-9);
      for (double t_min = 0.0; crossings < wanted;) {
        const std::optional<GlassHit> hit =
            glass.hit(Ray{piece.origin, piece.direction, t_min, piece.t_max});
        if (!hit) break;
        if (crossings++ == layer) {
          held_depth = seg.depth_begin + hit->t;
          // Outward: against the ray where it enters (even crossings), along it where it leaves.
          const bool along = glm::dot(hit->normal, seg.per_depth) > 0;
          held_normal = along == (layer % 2 == 1) ? hit->normal : -hit->normal;
        }
        t_min = hit->t + gap;
      }
      if (crossings == wanted) break;
    }
    if (crossings < wanted) return;
    image.depth[t] = float(held_depth);
    image.normal[t] = glm::vec4(glm::vec3(glm::normalize(held_normal)), 0.0f);
    image.colour[t] = glm::vec4(1.0f);
    image.object[t] = 1;
  });
  return std::make_unique<GlassFaceMap>(std::move(cameras), std::move(image),
                                        glass_face_search_bounds(bounds));
}

}  // namespace occam
