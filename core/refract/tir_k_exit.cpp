#include "refract/tir_k_exit.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "refract/image_space_exit.h"
#include "util/error.h"

namespace occam {
namespace {

// Where a point lies against the spans of its texel.
enum class Side : uint8_t { kInside, kBefore, kBehind, kOff };

struct Sample {
  Side side = Side::kOff;
  int span =
      -1;  // kInside: the span holding the point; kBefore/kBehind: the span just after/before
  uint32_t texel = 0;
  double depth = 0.0;  // the point's depth in the maps' camera
};

class SpanMarch {
 public:
  explicit SpanMarch(std::span<const GlassFaceMap* const> layers)
      : layers_(layers.begin(), layers.end()), bounds_(layers.front()->target().bounds) {
    if (layers_.size() < 2 || layers_.size() % 2 != 0)
      throw Error(fmt::format("tir_k needs an even number of face maps, 2 at least; got {}",
                              layers_.size()));
    // Half a texel's footprint, the glass being fitted to the maps' image: a step no face can
    // hide between. (Read off the image, not the camera, which may be singular at the centre, as
    // a SPOC is at its pole.)
    const GlassFaceMap& first = *layers_.front();
    step_ = bounds_.radius / double(std::max(first.image().width, first.image().height));
  }

  // Where the ray from `from` along unit `d` leaves the span it is in: the crossing point and
  // the outward normal of the face it meets.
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
  double depth(size_t layer, uint32_t texel) const {
    return double(layers_[layer]->image().depth[texel]);
  }

  Sample sample(const glm::dvec3& p) const {
    Sample s;
    const GlassFaceMap& first = *layers_.front();
    const auto ip = first.camera_d().project(p);
    if (!ip) return s;
    const int x = int(std::floor(ip->pixel.x)), y = int(std::floor(ip->pixel.y));
    if (x < 0 || y < 0 || x >= first.image().width || y >= first.image().height) return s;
    s.texel = uint32_t(y * first.image().width + x);
    s.depth = ip->depth;
    for (size_t j = 0; 2 * j + 1 < layers_.size(); ++j) {
      // A span is held where both its faces are; later spans never are where this one is not.
      if (!layers_[2 * j + 1]->image().covered(s.texel)) break;
      s.span = int(j);
      if (s.depth < depth(2 * j, s.texel)) {
        s.side = Side::kBefore;
        return s;
      }
      if (s.depth <= depth(2 * j + 1, s.texel)) {
        s.side = Side::kInside;
        return s;
      }
      s.side = Side::kBehind;
    }
    return s;
  }

  // The length of the ray inside the maps' bounds.
  double chord(const glm::dvec3& from, const glm::dvec3& d) const {
    const glm::dvec3 oc = from - bounds_.center;
    const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - bounds_.radius * bounds_.radius;
    return std::max(0.0, -b + std::sqrt(std::max(0.0, b * b - c)));
  }

  // Bisects [t_in, t_out] to the span's edge and reads the face the ray meets there: the face of
  // the span it was in that lies on the side it left by.
  std::optional<ExitEstimate> crossing(const glm::dvec3& from, const glm::dvec3& d, double t_in,
                                       double t_out) const {
    Sample inside = sample(from + t_in * d), outside = sample(from + t_out * d);
    for (int i = 0; i < 24; ++i) {
      const double t = 0.5 * (t_in + t_out);
      const Sample s = sample(from + t * d);
      (s.side == Side::kInside ? t_in : t_out) = t;
      (s.side == Side::kInside ? inside : outside) = s;
    }
    const size_t span = size_t(inside.span);
    uint32_t texel = outside.texel;
    size_t face = 0;
    if (outside.side != Side::kOff && layers_[2 * span + 1]->image().covered(texel)) {
      face = outside.depth < depth(2 * span, texel) ? 2 * span : 2 * span + 1;
    } else {
      // Off the span at its silhouette: the face nearer in depth at the last inside texel.
      texel = inside.texel;
      const double to_front = inside.depth - depth(2 * span, texel);
      const double to_back = depth(2 * span + 1, texel) - inside.depth;
      face = to_front < to_back ? 2 * span : 2 * span + 1;
    }
    const glm::dvec3 n = glm::dvec3(glm::vec3(layers_[face]->image().normal[texel]));
    if (!(glm::length(n) > 0.0)) return std::nullopt;
    return ExitEstimate{from + 0.5 * (t_in + t_out) * d, glm::normalize(n)};
  }

  std::vector<const GlassFaceMap*> layers_;
  BoundingSphere bounds_;
  double step_ = 0.0;
};

}  // namespace

ExitRays tir_k_exit_rays(const GlassSurface& glass, std::span<const GlassFaceMap* const> layers,
                         const Eye& eye, int resolution, double index, int max_bounces) {
  const SpanMarch march(layers);
  return image_space_exit_rays(glass, eye, resolution, index, max_bounces,
                               [&](const InsideRay& r) { return march.exit(r.from, r.direction); });
}

}  // namespace occam
