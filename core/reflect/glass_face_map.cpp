#include "reflect/glass_face_map.h"

#include <tbb/parallel_for.h>

#include <fmt/format.h>

#include "cameras/registry.h"
#include "render/placement.h"
#include "util/error.h"

namespace occam {

std::unique_ptr<GlassFaceMap> capture_glass_faces(const GlassSurface& glass,
                                                  const BoundingSphere& bounds,
                                                  const glm::dvec3& eye, int resolution,
                                                  int layer) {
  if (layer < 0) throw Error(fmt::format("glass face layer {} (expected >= 0)", layer));
  auto m = std::make_unique<GlassFaceMap>();
  const ParamSet params = place_camera_at("pinhole", eye, bounds, resolution);
  m->camera_f = make_camera<float>("pinhole", params);
  m->camera_d = make_camera<double>("pinhole", params);
  m->image = ImpostorImage(m->camera_d->width(), m->camera_d->height());
  tbb::parallel_for(size_t(0), m->image.size(), [&](size_t t) {
    const glm::dvec2 pixel(double(t % size_t(m->image.width)) + 0.5,
                           double(t / size_t(m->image.width)) + 0.5);
    const RaySegment<double> seg = m->camera_d->ray(pixel).segments[0];
    // t in units of depth: the segment's direction advances one unit of depth.
    const Ray front{seg.at(seg.depth_begin), seg.per_depth, 0.0, seg.depth_end - seg.depth_begin};
    // Crossings up to `layer`, and the exit after it when it enters.
    const int wanted = layer + 1 + (layer % 2 == 0 ? 1 : 0);
    const double gap = 1e-6 * (seg.depth_end - seg.depth_begin);
    std::optional<GlassHit> held, next;
    double t_min = 0.0;
    for (int k = 0; k < wanted; ++k) {
      next = glass.hit(Ray{front.origin, front.direction, t_min, front.t_max});
      if (!next) return;
      if (k == layer) held = next;
      t_min = next->t + gap;
    }
    const std::optional<GlassHit>& out = held;
    // Outward: against the texel's ray where it enters (even crossings), along it where it
    // leaves.
    const bool along = glm::dot(out->normal, seg.per_depth) > 0;
    const glm::dvec3 n = along == (layer % 2 == 1) ? out->normal : -out->normal;
    m->image.depth[t] = float(seg.depth_begin + out->t);
    m->image.normal[t] = glm::vec4(glm::vec3(n), 0.0f);
    m->image.colour[t] = glm::vec4(1.0f);
    m->image.object[t] = 1;
  });
  m->pyramid = DepthPyramid(m->image);
  // The search clips rays to the bounds: a margin lets a ray reach past a face that lies on them
  // (a sphere's), so its crossing is seen.
  m->target = std::make_unique<ImpostorTarget>(ImpostorTarget{
      m->image, m->pyramid, *m->camera_f, BoundingSphere{bounds.center, 1.1 * bounds.radius}});
  set_billboard_plane(*m->target);
  return m;
}

}  // namespace occam
