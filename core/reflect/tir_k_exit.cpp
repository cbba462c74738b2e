#include "reflect/tir_k_exit.h"

#include <algorithm>
#include <cmath>

#include "reflect/image_space_exit.h"

namespace occam {
namespace {

// Where a point lies against the two layers of its texel.
enum class Side : uint8_t { kInside, kFront, kBack, kOff };

struct Sample {
  Side side = Side::kOff;
  uint32_t texel = 0;
  double depth = 0.0;  // the point's depth in the maps' camera
};

class TwoLayerMarch {
 public:
  TwoLayerMarch(const GlassFaceMap& front, const GlassFaceMap& back)
      : front_(front), back_(back), bounds_(front.target->bounds) {
    // Half a texel's footprint at the glass's centre: a step no layer can hide between.
    const auto centre = front.camera_d->project(bounds_.center);
    const auto a = front.camera_d->unproject(centre->pixel, centre->depth);
    const auto b = front.camera_d->unproject(centre->pixel + glm::dvec2(1.0, 0.0), centre->depth);
    step_ = 0.5 * glm::distance(*a, *b);
  }

  // Where the ray from `from` along unit `d` leaves the span between the layers: the crossing
  // point and the outward normal of the layer it meets.
  std::optional<ExitEstimate> exit(const glm::dvec3& from, const glm::dvec3& d) const {
    const double length = chord(from, d);
    const int steps = int(std::min(8192.0, std::ceil(length / step_)));
    // The first samples may fall outside the span their texel holds (the faces are stored at
    // texel centres): the march starts at the first inside sample within two texels.
    double t_in = -1.0;
    for (int i = 1; i <= steps; ++i) {
      const double t = length * double(i) / double(steps);
      const Sample s = sample(from + t * d);
      if (s.side == Side::kInside) {
        t_in = t;
        continue;
      }
      if (t_in < 0.0) {
        if (t > 4.0 * step_) return std::nullopt;
        continue;
      }
      return crossing(from, d, t_in, t);
    }
    return std::nullopt;
  }

 private:
  Sample sample(const glm::dvec3& p) const {
    Sample s;
    const auto ip = front_.camera_d->project(p);
    if (!ip) return s;
    const int x = int(std::floor(ip->pixel.x)), y = int(std::floor(ip->pixel.y));
    if (x < 0 || y < 0 || x >= front_.image.width || y >= front_.image.height) return s;
    s.texel = uint32_t(y * front_.image.width + x);
    s.depth = ip->depth;
    if (!front_.image.covered(s.texel) || !back_.image.covered(s.texel)) return s;
    if (s.depth < double(front_.image.depth[s.texel]))
      s.side = Side::kFront;
    else if (s.depth > double(back_.image.depth[s.texel]))
      s.side = Side::kBack;
    else
      s.side = Side::kInside;
    return s;
  }

  // The length of the ray inside the maps' bounds.
  double chord(const glm::dvec3& from, const glm::dvec3& d) const {
    const glm::dvec3 oc = from - bounds_.center;
    const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - bounds_.radius * bounds_.radius;
    return std::max(0.0, -b + std::sqrt(std::max(0.0, b * b - c)));
  }

  // Bisects [t_in, t_out] to the span's edge and reads the layer the ray meets there.
  std::optional<ExitEstimate> crossing(const glm::dvec3& from, const glm::dvec3& d, double t_in,
                                       double t_out) const {
    Sample inside = sample(from + t_in * d), outside = sample(from + t_out * d);
    for (int i = 0; i < 24; ++i) {
      const double t = 0.5 * (t_in + t_out);
      const Sample s = sample(from + t * d);
      (s.side == Side::kInside ? t_in : t_out) = t;
      (s.side == Side::kInside ? inside : outside) = s;
    }
    const GlassFaceMap* layer = outside.side == Side::kFront  ? &front_
                                : outside.side == Side::kBack ? &back_
                                                              : nullptr;
    uint32_t texel = outside.texel;
    if (!layer) {
      // Off the glass at its silhouette: the layer nearer in depth at the last inside texel.
      texel = inside.texel;
      const double to_front = inside.depth - double(front_.image.depth[texel]);
      const double to_back = double(back_.image.depth[texel]) - inside.depth;
      layer = to_front < to_back ? &front_ : &back_;
    }
    const glm::dvec3 n = glm::dvec3(glm::vec3(layer->image.normal[texel]));
    if (!(glm::length(n) > 0.0)) return std::nullopt;
    return ExitEstimate{from + 0.5 * (t_in + t_out) * d, glm::normalize(n)};
  }

  const GlassFaceMap& front_;
  const GlassFaceMap& back_;
  BoundingSphere bounds_;
  double step_ = 0.0;
};

}  // namespace

ExitRays tir_k_exit_rays(const GlassSurface& glass, const GlassFaceMap& front,
                         const GlassFaceMap& back, const Eye& eye, int resolution, double index,
                         int max_bounces) {
  const TwoLayerMarch march(front, back);
  return image_space_exit_rays(glass, eye, resolution, index, max_bounces,
                               [&](const InsideRay& r) { return march.exit(r.from, r.direction); });
}

}  // namespace occam
