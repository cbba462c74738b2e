#include "intersect/cpu_intersect.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "shaders/device_interface.h"

namespace occam {
namespace {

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

  Outcome run(Method method);

 private:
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
  Outcome hierarchical(T t0, T t1);
  T step_for_pixels(T t, T pixels, T span) const;
  T box_min_depth(int level, Vec2<T> lo, Vec2<T> hi) const;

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
BasicRayOutcome<T> Search<T>::billboard() {
  Outcome out;
  out.steps = 1;
  const Vec3<T> normal(target_.billboard_normal);
  const T denom = glm::dot(normal, dir_);
  const T t = (T(target_.billboard_offset) - glm::dot(normal, origin_)) / denom;
  if (!(std::abs(denom) > T(1e-8)) || !(t > 0)) {
    out.reason = EndReason::kMissedBounds;
    return out;
  }
  const Probe<T> p = probe(t);
  if (!p.in_domain)
    out.reason = EndReason::kOutsideDomain;
  else if (!p.in_image || !target_.image.covered(p.texel))
    out.reason = EndReason::kLeftImage;
  else
    out = {t, at(t), p.texel, EndReason::kHit, 1};
  return out;
}

template <typename T>
BasicRayOutcome<T> Search<T>::linear_binary(T t0, T t1) {
  Outcome out;
  // Fixed steps: as many as the chord of the ray's image needs at the stride, within max_steps.
  March m = start(t0, out);
  if (out.hit()) return out;
  const Probe<T> last = probe(t1);
  int n = params_.max_steps;
  if (m.prev.in_domain && last.in_domain)
    n = std::clamp(int(std::ceil(glm::length(last.pixel - m.prev.pixel) / params_.stride_px)), 1,
                   params_.max_steps);
  for (int i = 1; i <= n; ++i) {
    ++out.steps;
    if (advance(m, t0 + (t1 - t0) * T(i - 1) / T(n), t0 + (t1 - t0) * T(i) / T(n), out)) return out;
  }
  return finish(out, m.any_domain, m.rejected);
}

template <typename T>
BasicRayOutcome<T> Search<T>::curve(T t0, T t1) {
  Outcome out;
  March m = start(t0, out);
  if (out.hit()) return out;
  for (T t = t0; t < t1;) {
    if (int(out.steps) >= params_.max_steps) {
      out.reason = EndReason::kOutOfSteps;
      return out;
    }
    ++out.steps;
    const T next = std::min(t1, t + step_for_pixels(t, params_.stride_px, t1 - t0));
    if (advance(m, t, next, out)) return out;
    t = next;
  }
  return finish(out, m.any_domain, m.rejected);
}

template <typename T>
BasicRayOutcome<T> Search<T>::dda(T t0, T t1) {
  // Perspective-correct DDA (McGuire & Mara 2014) on each stretch of the ray inside one
  // projective piece of the camera (one for a pinhole, one per frustum crossed for a graph
  // camera): there the image is a line along which 1/w and t/w are affine, so every texel on it
  // is visited once.
  Outcome out;
  std::array<ProjectiveSpan<T>, Camera<T>::kMaxProjectiveSpans> spans;
  const int count = camera_.projective_spans(origin_, dir_, t0, t1, spans);
  bool any_domain = false;
  for (int i = 0; i < count; ++i)
    if (dda_span(spans[size_t(i)], out, any_domain)) return out;
  return finish(out, any_domain, false);
}

template <typename T>
bool Search<T>::dda_span(const ProjectiveSpan<T>& span, Outcome& out, bool& any_domain) {
  const Camera<T>& camera = camera_;
  T t0 = span.t_begin, t1 = span.t_end;
  if (!clip_to_domain(t0, t1, span.piece)) return false;
  any_domain = true;
  const auto a = camera.project_in_piece(at(t0), span.piece);
  const auto b = camera.project_in_piece(at(t1), span.piece);
  if (!a || !b) return false;
  const T k0 = T(1.0) / a->w, k1 = T(1.0) / b->w;
  const T q0 = t0 * k0, q1 = t1 * k1;
  const auto t_at = [&](T u) { return glm::mix(q0, q1, u) / glm::mix(k0, k1, u); };
  // The ray's depth a fraction u along the span's image.
  const bool depth_is_w = camera.caps().depth_is_w;
  const auto depth_at = [&](T u) {
    if (depth_is_w) return T(1.0) / glm::mix(k0, k1, u);
    const auto p = camera.project_in_piece(at(t_at(u)), span.piece);
    return p ? p->depth : kNoSurface<T>;
  };
  const Vec2<T> delta = b->pixel - a->pixel;
  const int n = std::max(
      1, int(std::ceil(std::max(std::abs(delta.x), std::abs(delta.y)) / params_.stride_px)));
  for (int i = 0; i <= n; ++i) {
    if (int(out.steps) >= params_.max_steps) {
      out.reason = EndReason::kOutOfSteps;
      return true;
    }
    ++out.steps;
    const T s = T(i) / T(n);
    const Vec2<T> pixel = a->pixel + s * delta;
    const int x = int(std::floor(pixel.x)), y = int(std::floor(pixel.y));
    if (x < 0 || y < 0 || x >= target_.image.width || y >= target_.image.height) continue;
    const uint32_t texel = uint32_t(y * target_.image.width + x);
    if (!target_.image.covered(texel)) continue;
    // The ray's depth interval over this step, half a step either side.
    const T half = T(0.5) / T(n);
    const T u_lo = std::max(T(0.0), s - half), u_hi = std::min(T(1.0), s + half);
    const T z_lo = depth_at(u_lo), z_hi = depth_at(u_hi);
    const T scene = target_.image.depth[texel];
    const T ray_min = std::min(z_lo, z_hi), ray_max = std::max(z_lo, z_hi);
    if (ray_max >= scene && ray_min <= scene + thickness_) {
      // The step's t interval; bisect it where the ray crosses the surface (a ray nearly along its
      // own pixel ray images to a single step, and the step alone would place it anywhere on it).
      const T ta = t_at(u_lo), tb = t_at(u_hi);
      if (probe(ta).gap < 0 && refine(ta, tb, out)) return true;
      out.t = t_at(s);
      out.position = at(out.t);
      out.texel = texel;
      out.reason = EndReason::kHit;
      return true;
    }
  }
  return false;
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

template <typename T>
BasicRayOutcome<T> Search<T>::hierarchical(T t0, T t1) {
  // Walks exactly the samples `curve` visits, but tests groups of 2^level of them at once against
  // the min-max pyramid, reading texels only where a group may meet a surface. A group is skipped
  // when every sample in it lies in front of every surface in the cells around it, so no crossing
  // curve could see is skipped: it never misses a hit curve finds, and finds it at the same t.
  Outcome out;
  const DepthPyramid& pyr = target_.pyramid;
  const int top = std::min(pyr.level_count() - 1, 6);
  int level = std::min(3, top);
  March m = start(t0, out);
  if (out.hit()) return out;
  T t = t0;
  while (t < t1) {
    if (int(out.steps) >= params_.max_steps) {
      out.reason = EndReason::kOutOfSteps;
      return out;
    }
    ++out.steps;
    if (level > 0 && m.prev.in_domain) {
      Vec2<T> lo = m.prev.pixel, hi = m.prev.pixel;
      T ray_max = m.prev.ray_depth, tt = t;
      bool bounded = true;
      for (int j = 0; j < (1 << level) && tt < t1; ++j) {
        tt = std::min(t1, tt + step_for_pixels(tt, params_.stride_px, t1 - t0));
        const auto ip = camera_.project(at(tt));
        if (!ip) {
          bounded = false;
          break;
        }
        lo = glm::min(lo, ip->pixel);
        hi = glm::max(hi, ip->pixel);
        ray_max = std::max(ray_max, ip->depth);
      }
      if (bounded && ray_max < box_min_depth(level, lo - T(1.0), hi + T(1.0))) {
        m.prev = probe(tt);
        m.any_domain = true;
        t = tt;
        level = std::min(level + 1, top);
      } else {
        --level;
      }
      continue;
    }
    // Level 0: one step of curve.
    const T next = std::min(t1, t + step_for_pixels(t, params_.stride_px, t1 - t0));
    if (advance(m, t, next, out)) return out;
    t = next;
    level = std::min(1, top);
  }
  return finish(out, m.any_domain, m.rejected);
}

template <typename T>
T Search<T>::box_min_depth(int level, Vec2<T> lo, Vec2<T> hi) const {
  const DepthPyramid::Level& L = target_.pyramid.levels[size_t(level)];
  const int x0 = std::max(0, int(std::floor(lo.x)) >> level),
            y0 = std::max(0, int(std::floor(lo.y)) >> level);
  const int x1 = std::min(L.width - 1, int(std::floor(hi.x)) >> level);
  const int y1 = std::min(L.height - 1, int(std::floor(hi.y)) >> level);
  T m = DepthPyramid::kEmptyMin;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) m = std::min(m, T(target_.pyramid.cell(level, x, y).x));
  return m;
}

template <typename T>
BasicRayOutcome<T> Search<T>::run(Method method) {
  if (method == Method::kBillboard) return billboard();
  T t0 = 0, t1 = 0;
  if (!clip(t0, t1)) return {0, Vec3<T>(0), 0, EndReason::kMissedBounds, 0};
  switch (method) {
    case Method::kLinearBinary:
      return linear_binary(t0, t1);
    case Method::kCurve:
      return curve(t0, t1);
    case Method::kDda:
      return dda(t0, t1);
    case Method::kHierarchical:
      return hierarchical(t0, t1);
    default:
      throw Error(std::string("intersect_cpu cannot answer method ") +
                  std::string(method_name(method)));
  }
}

}  // namespace

template <typename T>
BasicRayOutcome<T> intersect_cpu_in(Method method, const ImpostorTarget& target,
                                    const Camera<T>& camera, const IntersectParams& params,
                                    const Ray& ray) {
  return Search<T>(target, camera, params, ray).run(method);
}
template BasicRayOutcome<float> intersect_cpu_in(Method, const ImpostorTarget&,
                                                 const Camera<float>&, const IntersectParams&,
                                                 const Ray&);
template BasicRayOutcome<double> intersect_cpu_in(Method, const ImpostorTarget&,
                                                  const Camera<double>&, const IntersectParams&,
                                                  const Ray&);

RayOutcome intersect_cpu(Method method, const ImpostorTarget& target, const IntersectParams& params,
                         const Ray& ray) {
  return intersect_cpu_in(method, target, target.camera, params, ray);
}

double intersect_cpu(Method method, const ImpostorTarget& target, const IntersectParams& params,
                     std::span<const Ray> rays, std::span<RayOutcome> out) {
  std::string why;
  if (!method_supports(method, target.camera.caps(), &why))
    throw Error(std::string(method_name(method)) + " on camera '" +
                std::string(target.camera.name()) + "': " + why);
  const auto start = std::chrono::steady_clock::now();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 256),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i)
                        out[i] = intersect_cpu(method, target, params, rays[i]);
                    });
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

void set_billboard_plane(ImpostorTarget& target) {
  const glm::vec2 centre(0.5f * float(target.camera.width()), 0.5f * float(target.camera.height()));
  const float n = target.camera.near_depth();
  const auto a = target.camera.unproject(centre, n), b = target.camera.unproject(centre, n + 1.0f);
  const glm::vec3 axis = a && b ? glm::normalize(*b - *a) : glm::vec3(0, 0, 1);
  target.billboard_normal = -axis;
  target.billboard_offset = glm::dot(target.billboard_normal, glm::vec3(target.bounds.center));
}

}  // namespace occam
