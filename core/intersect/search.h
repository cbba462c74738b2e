#pragma once
// The search state the CPU reference's methods share (cpu_intersect.cpp, hierarchical_search.cpp):
// one ray against one impostor, in the precision T of its camera.
#include <algorithm>
#include <array>
#include <cmath>

#include "groundtruth/ray.h"
#include "intersect/impostor_target.h"
#include "intersect/method.h"
#include "shaders/device_interface.h"

namespace occam::detail {

// The GPU twin's value (finite, as GLSL needs), so both searches compare the same numbers.
template <typename T>
constexpr T kNoSurface = T(device::kNoSurface);

// One look at the impostor from a point of the ray.
template <typename T>
struct Probe {
  bool in_domain = false;  // the camera projects the point
  bool in_image = false;
  T ray_depth = 0;
  T gap = kNoSurface<T>;  // ray depth - stored depth: < 0 in front of the surface, >= 0 behind
  uint32_t texel = 0;
  Vec2<T> pixel{0};
};

template <typename T>
class Search {
 public:
  using Outcome = BasicRayOutcome<T>;
  Search(const ImpostorTarget& t, const Camera<T>& camera, const IntersectParams& p, const Ray& r)
      : target_(t),
        camera_(camera),
        params_(p),
        origin_(Vec3<T>(r.origin)),
        dir_(Vec3<T>(r.direction)),
        thickness_(p.thickness * T(t.bounds.radius)) {}

  // The answer, with `cells` counting every texel and pyramid cell the search read.
  Outcome run(Method method);

 private:
  Outcome answer(Method method);
  Vec3<T> at(T t) const { return origin_ + t * dir_; }
  Probe<T> probe(T t) const;
  bool clip(T& t0, T& t1) const;
  // Bisects [ta, tb] (gap < 0 at ta, >= 0 at tb); accepts the crossing if the gap at the end is
  // within the thickness, so a jump behind a silhouette is rejected.
  bool refine(T ta, T tb, Outcome& out);
  bool crossing(const Probe<T>& a, const Probe<T>& b) const {
    return a.in_image && b.in_image && a.gap < 0 && b.gap >= 0;
  }
  Outcome finish(Outcome out, bool any_domain, bool rejected) const;

  // The state of a march along the ray, and one step of it: probe `to`, and on a crossing from
  // `from` refine it. True when a hit was accepted (then `out` holds it).
  struct March {
    Probe<T> prev;
    bool any_domain = false, rejected = false;
  };
  // The march's first probe, at the bounding sphere's entry. Nothing lies outside that sphere,
  // so a ray that enters it already behind its texel's stored depth, within the thickness, met
  // the surface at the entry: a texel holds one depth for its centre, and on a surface sloping
  // within the texel the entry point can lie behind it. Marching on would never see a crossing.
  March start(T t0, Outcome& out) const {
    March m{probe(t0)};
    m.any_domain = m.prev.in_domain;
    if (m.prev.in_image && m.prev.gap >= 0 && m.prev.gap <= thickness_) {
      out.t = t0;
      out.position = at(t0);
      out.texel = m.prev.texel;
      out.reason = EndReason::kHit;
      out.steps = 1;
    }
    return m;
  }
  bool advance(March& m, T from, T to, Outcome& out);

  Outcome billboard();
  Outcome linear_binary(T t0, T t1);
  Outcome curve(T t0, T t1);
  Outcome dda(T t0, T t1);
  // One span of dda; true when the search ends in it (a hit, or out of steps).
  bool dda_span(const ProjectiveSpan<T>& span, Outcome& out, bool& any_domain);
  // Shrinks [t0, t1] to the part inside the camera's domain (a line enters it once, before near,
  // and leaves once, past far), since dda needs both ends projected; false when none is.
  bool clip_to_domain(T& t0, T& t1, int piece) const;
  T step_for_pixels(T t, T pixels, T span) const;

  // hierarchical_search.cpp: the walk of the min-max pyramid on cameras whose ray images are
  // lines piece by piece (perspective_dda), and the grouped march for the others.
  Outcome hierarchical(T t0, T t1);
  struct SpanLine;
  bool walk_span(const ProjectiveSpan<T>& span, March& m, T& t_last, Outcome& out);
  bool march_tile(const SpanLine& line, T u0, T u1, March& m, T& t_last, Outcome& out);
  Outcome grouped_march(T t0, T t1);
  T box_min_depth(int level, Vec2<T> lo, Vec2<T> hi, Outcome& out) const;

  const ImpostorTarget& target_;
  const Camera<T>& camera_;  // target_'s camera, or its double twin
  const IntersectParams& params_;
  Vec3<T> origin_, dir_;
  T thickness_;
};

template <typename T>
Probe<T> Search<T>::probe(T t) const {
  Probe<T> p;
  const auto ip = camera_.project(at(t));
  if (!ip) return p;
  p.in_domain = true;
  p.ray_depth = ip->depth;
  p.pixel = ip->pixel;
  const int x = int(std::floor(ip->pixel.x)), y = int(std::floor(ip->pixel.y));
  if (x < 0 || y < 0 || x >= target_.image.width || y >= target_.image.height) return p;
  p.in_image = true;
  p.texel = uint32_t(y * target_.image.width + x);
  if (target_.image.covered(p.texel)) p.gap = ip->depth - target_.image.depth[p.texel];
  return p;
}

template <typename T>
bool Search<T>::clip(T& t0, T& t1) const {
  const Vec3<T> oc = origin_ - Vec3<T>(target_.bounds.center);
  const T b = glm::dot(oc, dir_);
  const T c = glm::dot(oc, oc) - T(target_.bounds.radius * target_.bounds.radius);
  const T disc = b * b - c;
  if (disc < 0) return false;
  const T s = std::sqrt(disc);
  t0 = std::max(-b - s, T(1e-5) * T(target_.bounds.radius));
  t1 = -b + s;
  return t1 > t0;
}

template <typename T>
bool Search<T>::refine(T ta, T tb, Outcome& out) {
  for (int i = 0; i < params_.refine_steps; ++i) {
    const T tm = T(0.5) * (ta + tb);
    const Probe<T> m = probe(tm);
    ++out.steps;
    if (m.in_image && m.gap >= 0)
      tb = tm;
    else
      ta = tm;
  }
  const Probe<T> end = probe(tb);
  if (!end.in_image || end.gap < 0 || end.gap > thickness_) return false;
  out.t = tb;
  out.position = at(tb);
  out.texel = end.texel;
  out.reason = EndReason::kHit;
  return true;
}

template <typename T>
BasicRayOutcome<T> Search<T>::finish(Outcome out, bool any_domain, bool rejected) const {
  if (out.reason == EndReason::kHit || out.reason == EndReason::kOutOfSteps) return out;
  out.reason = rejected     ? EndReason::kRejected
               : any_domain ? EndReason::kLeftImage
                            : EndReason::kOutsideDomain;
  return out;
}

template <typename T>
bool Search<T>::advance(March& m, T from, T to, Outcome& out) {
  const Probe<T> cur = probe(to);
  m.any_domain |= cur.in_domain;
  if (crossing(m.prev, cur)) {
    if (refine(from, to, out)) return true;
    m.rejected = true;
  }
  m.prev = cur;
  return false;
}

// The t-step that moves the ray's image by about `pixels`, from the camera's analytic speed.
template <typename T>
T Search<T>::step_for_pixels(T t, T pixels, T span) const {
  const auto speed = camera_.ray_speed(at(t), dir_);
  const T min_step = span * T(1e-5);
  if (!speed || *speed <= 0) return std::max(min_step, span / T(params_.max_steps));
  return std::clamp(pixels / *speed, min_step, span);
}

template <typename T>
bool Search<T>::clip_to_domain(T& t0, T& t1, int piece) const {
  const auto inside = [&](T t) { return camera_.project_in_piece(at(t), piece).has_value(); };
  const bool in0 = inside(t0), in1 = inside(t1);
  if (in0 && in1) return true;
  T seed = in0 ? t0 : t1;
  bool found = in0 || in1;
  for (int k = 1; k < 16 && !found; ++k) {  // both ends out: look for the part between them
    seed = t0 + (t1 - t0) * T(k) / T(16.0);
    found = inside(seed);
  }
  if (!found) return false;
  const auto edge = [&](T in, T out) {
    for (int i = 0; i < 32; ++i) {
      const T mid = T(0.5) * (in + out);
      (inside(mid) ? in : out) = mid;
    }
    return in;
  };
  if (!in0) t0 = edge(seed, t0);
  if (!in1) t1 = edge(seed, t1);
  return true;
}

}  // namespace occam::detail
