#include "reflect/glass_face_map.h"

#include <tbb/parallel_for.h>

#include <fmt/format.h>

#include "cameras/registry.h"
#include "capture/exact_capture.h"
#include "render/placement.h"
#include "util/error.h"

namespace occam {

std::unique_ptr<GlassFaceMap> placed_glass_face_map(std::string_view camera,
                                                    const BoundingSphere& bounds,
                                                    const glm::dvec3& eye, int resolution,
                                                    const ParamSet& camera_params) {
  auto m = std::make_unique<GlassFaceMap>();
  ParamSet params = place_camera_at(camera, eye, bounds, resolution);
  for (const auto& [key, value] : camera_params.values()) params.set(key, value.value, value.where);
  m->camera_f = make_camera<float>(camera, params);
  m->camera_d = make_camera<double>(camera, params);
  m->image = ImpostorImage(m->camera_d->width(), m->camera_d->height());
  return m;
}

void finish_glass_face_map(GlassFaceMap& m, const BoundingSphere& bounds) {
  m.pyramid = DepthPyramid(m.image);
  // The search clips rays to the bounds: a margin lets a ray reach past a face that lies on them
  // (a sphere's), so its crossing is seen.
  m.target = std::make_unique<ImpostorTarget>(ImpostorTarget{
      m.image, m.pyramid, *m.camera_f, BoundingSphere{bounds.center, 1.1 * bounds.radius}});
  set_billboard_plane(*m.target);
}

std::unique_ptr<GlassFaceMap> capture_glass_faces(const GlassSurface& glass,
                                                  const BoundingSphere& bounds,
                                                  const glm::dvec3& eye, int resolution, int layer,
                                                  std::string_view camera,
                                                  const ParamSet& camera_params) {
  if (layer < 0) throw Error(fmt::format("glass face layer {} (expected >= 0)", layer));
  auto m = placed_glass_face_map(camera, bounds, eye, resolution, camera_params);
  // Crossings up to `layer`, and the exit after it when it enters.
  const int wanted = layer + 1 + (layer % 2 == 0 ? 1 : 0);
  tbb::parallel_for(size_t(0), m->image.size(), [&](size_t t) {
    const glm::dvec2 pixel(double(t % size_t(m->image.width)) + 0.5,
                           double(t / size_t(m->image.width)) + 0.5);
    int crossings = 0;
    double held_depth = 0.0;
    glm::dvec3 held_normal(0.0);
    for (const RaySegment<double>& seg : traceable_pieces(*m->camera_d, pixel, 256)) {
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
    m->image.depth[t] = float(held_depth);
    m->image.normal[t] = glm::vec4(glm::vec3(glm::normalize(held_normal)), 0.0f);
    m->image.colour[t] = glm::vec4(1.0f);
    m->image.object[t] = 1;
  });
  finish_glass_face_map(*m, bounds);
  return m;
}

}  // namespace occam
