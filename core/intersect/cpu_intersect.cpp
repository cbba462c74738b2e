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

// The GPU twin's value, so both searches compare the same numbers.
constexpr float kNoSurface = device::kNoSurface;

// One look at the impostor from a point of the ray.
struct Probe {
  bool in_domain = false;  // the camera projects the point
  bool in_image = false;
  float ray_depth = 0;
  float gap = kNoSurface;  // ray depth - stored depth: < 0 in front of the surface, >= 0 behind
  uint32_t texel = 0;
  glm::vec2 pixel{0};
};

class Search {
 public:
  Search(const ImpostorTarget& t, const IntersectParams& p, const Ray& r)
      : target_(t),
        params_(p),
        origin_(r.origin),
        dir_(r.direction),
        thickness_(p.thickness * float(t.bounds.radius)) {}

  RayOutcome run(Method method);

 private:
  glm::vec3 at(float t) const { return origin_ + t * dir_; }
  Probe probe(float t) const;
  bool clip(float& t0, float& t1) const;
  // Bisects [ta, tb] (gap < 0 at ta, >= 0 at tb); accepts the crossing if the gap at the end is
  // within the thickness, so a jump behind a silhouette is rejected.
  bool refine(float ta, float tb, RayOutcome& out);
  bool crossing(const Probe& a, const Probe& b) const {
    return a.in_image && b.in_image && a.gap < 0 && b.gap >= 0;
  }
  RayOutcome finish(RayOutcome out, bool any_domain, bool rejected) const;

  // The state of a march along the ray, and one step of it: probe `to`, and on a crossing from
  // `from` refine it. True when a hit was accepted (then `out` holds it).
  struct March {
    Probe prev;
    bool any_domain = false, rejected = false;
  };
  // The march's first probe, at the bounding sphere's entry. Nothing lies outside that sphere,
  // so a ray that enters it already behind its texel's stored depth, within the thickness, met
  // the surface at the entry: a texel holds one depth for its centre, and on a surface sloping
  // within the texel the entry point can lie behind it. Marching on would never see a crossing.
  March start(float t0, RayOutcome& out) const {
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
  bool advance(March& m, float from, float to, RayOutcome& out);

  RayOutcome billboard();
  RayOutcome linear_binary(float t0, float t1);
  RayOutcome curve(float t0, float t1);
  RayOutcome dda(float t0, float t1);
  // One span of dda; true when the search ends in it (a hit, or out of steps).
  bool dda_span(const ProjectiveSpan<float>& span, RayOutcome& out, bool& any_domain);
  // Shrinks [t0, t1] to the part inside the camera's domain (a line enters it once, before near,
  // and leaves once, past far), since dda needs both ends projected; false when none is.
  bool clip_to_domain(float& t0, float& t1, int piece) const;
  RayOutcome hierarchical(float t0, float t1);
  float step_for_pixels(float t, float pixels, float span) const;
  float box_min_depth(int level, glm::vec2 lo, glm::vec2 hi) const;

  const ImpostorTarget& target_;
  const IntersectParams& params_;
  glm::vec3 origin_, dir_;
  float thickness_;
};

Probe Search::probe(float t) const {
  Probe p;
  const auto ip = target_.camera.project(at(t));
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

bool Search::clip(float& t0, float& t1) const {
  const glm::vec3 oc = origin_ - glm::vec3(target_.bounds.center);
  const float b = glm::dot(oc, dir_);
  const float c = glm::dot(oc, oc) - float(target_.bounds.radius * target_.bounds.radius);
  const float disc = b * b - c;
  if (disc < 0) return false;
  const float s = std::sqrt(disc);
  t0 = std::max(-b - s, 1e-5f * float(target_.bounds.radius));
  t1 = -b + s;
  return t1 > t0;
}

bool Search::refine(float ta, float tb, RayOutcome& out) {
  for (int i = 0; i < params_.refine_steps; ++i) {
    const float tm = 0.5f * (ta + tb);
    const Probe m = probe(tm);
    ++out.steps;
    if (m.in_image && m.gap >= 0)
      tb = tm;
    else
      ta = tm;
  }
  const Probe end = probe(tb);
  if (!end.in_image || end.gap < 0 || end.gap > thickness_) return false;
  out.t = tb;
  out.position = at(tb);
  out.texel = end.texel;
  out.reason = EndReason::kHit;
  return true;
}

RayOutcome Search::finish(RayOutcome out, bool any_domain, bool rejected) const {
  if (out.reason == EndReason::kHit || out.reason == EndReason::kOutOfSteps) return out;
  out.reason = rejected     ? EndReason::kRejected
               : any_domain ? EndReason::kLeftImage
                            : EndReason::kOutsideDomain;
  return out;
}

bool Search::advance(March& m, float from, float to, RayOutcome& out) {
  const Probe cur = probe(to);
  m.any_domain |= cur.in_domain;
  if (crossing(m.prev, cur)) {
    if (refine(from, to, out)) return true;
    m.rejected = true;
  }
  m.prev = cur;
  return false;
}

// The t-step that moves the ray's image by about `pixels`, from the camera's analytic speed.
float Search::step_for_pixels(float t, float pixels, float span) const {
  const auto speed = target_.camera.ray_speed(at(t), dir_);
  const float min_step = span * 1e-5f;
  if (!speed || *speed <= 0) return std::max(min_step, span / float(params_.max_steps));
  return std::clamp(pixels / *speed, min_step, span);
}

RayOutcome Search::billboard() {
  RayOutcome out;
  out.steps = 1;
  const float denom = glm::dot(target_.billboard_normal, dir_);
  const float t = (target_.billboard_offset - glm::dot(target_.billboard_normal, origin_)) / denom;
  if (!(std::abs(denom) > 1e-8f) || !(t > 0)) {
    out.reason = EndReason::kMissedBounds;
    return out;
  }
  const Probe p = probe(t);
  if (!p.in_domain)
    out.reason = EndReason::kOutsideDomain;
  else if (!p.in_image || !target_.image.covered(p.texel))
    out.reason = EndReason::kLeftImage;
  else
    out = {t, at(t), p.texel, EndReason::kHit, 1};
  return out;
}

RayOutcome Search::linear_binary(float t0, float t1) {
  RayOutcome out;
  // Fixed steps: as many as the chord of the ray's image needs at the stride, within max_steps.
  March m = start(t0, out);
  if (out.hit()) return out;
  const Probe last = probe(t1);
  int n = params_.max_steps;
  if (m.prev.in_domain && last.in_domain)
    n = std::clamp(int(std::ceil(glm::length(last.pixel - m.prev.pixel) / params_.stride_px)), 1,
                   params_.max_steps);
  for (int i = 1; i <= n; ++i) {
    ++out.steps;
    if (advance(m, t0 + (t1 - t0) * float(i - 1) / float(n), t0 + (t1 - t0) * float(i) / float(n),
                out))
      return out;
  }
  return finish(out, m.any_domain, m.rejected);
}

RayOutcome Search::curve(float t0, float t1) {
  RayOutcome out;
  March m = start(t0, out);
  if (out.hit()) return out;
  for (float t = t0; t < t1;) {
    if (int(out.steps) >= params_.max_steps) {
      out.reason = EndReason::kOutOfSteps;
      return out;
    }
    ++out.steps;
    const float next = std::min(t1, t + step_for_pixels(t, params_.stride_px, t1 - t0));
    if (advance(m, t, next, out)) return out;
    t = next;
  }
  return finish(out, m.any_domain, m.rejected);
}

RayOutcome Search::dda(float t0, float t1) {
  // Perspective-correct DDA (McGuire & Mara 2014) on each stretch of the ray inside one
  // projective piece of the camera (one for a pinhole, one per frustum crossed for a graph
  // camera): there the image is a line along which 1/w and t/w are affine, so every texel on it
  // is visited once.
  RayOutcome out;
  std::array<ProjectiveSpan<float>, Camera<float>::kMaxProjectiveSpans> spans;
  const int count = target_.camera.projective_spans(origin_, dir_, t0, t1, spans);
  bool any_domain = false;
  for (int i = 0; i < count; ++i)
    if (dda_span(spans[size_t(i)], out, any_domain)) return out;
  return finish(out, any_domain, false);
}

bool Search::dda_span(const ProjectiveSpan<float>& span, RayOutcome& out, bool& any_domain) {
  const Camera<float>& camera = target_.camera;
  float t0 = span.t_begin, t1 = span.t_end;
  if (!clip_to_domain(t0, t1, span.piece)) return false;
  any_domain = true;
  const auto a = camera.project_in_piece(at(t0), span.piece);
  const auto b = camera.project_in_piece(at(t1), span.piece);
  if (!a || !b) return false;
  const float k0 = 1.0f / a->w, k1 = 1.0f / b->w;
  const float q0 = t0 * k0, q1 = t1 * k1;
  const auto t_at = [&](float u) { return glm::mix(q0, q1, u) / glm::mix(k0, k1, u); };
  // The ray's depth a fraction u along the span's image.
  const bool depth_is_w = camera.caps().depth_is_w;
  const auto depth_at = [&](float u) {
    if (depth_is_w) return 1.0f / glm::mix(k0, k1, u);
    const auto p = camera.project_in_piece(at(t_at(u)), span.piece);
    return p ? p->depth : kNoSurface;
  };
  const glm::vec2 delta = b->pixel - a->pixel;
  const int n = std::max(
      1, int(std::ceil(std::max(std::abs(delta.x), std::abs(delta.y)) / params_.stride_px)));
  for (int i = 0; i <= n; ++i) {
    if (int(out.steps) >= params_.max_steps) {
      out.reason = EndReason::kOutOfSteps;
      return true;
    }
    ++out.steps;
    const float s = float(i) / float(n);
    const glm::vec2 pixel = a->pixel + s * delta;
    const int x = int(std::floor(pixel.x)), y = int(std::floor(pixel.y));
    if (x < 0 || y < 0 || x >= target_.image.width || y >= target_.image.height) continue;
    const uint32_t texel = uint32_t(y * target_.image.width + x);
    if (!target_.image.covered(texel)) continue;
    // The ray's depth interval over this step, half a step either side.
    const float half = 0.5f / float(n);
    const float u_lo = std::max(0.0f, s - half), u_hi = std::min(1.0f, s + half);
    const float z_lo = depth_at(u_lo), z_hi = depth_at(u_hi);
    const float scene = target_.image.depth[texel];
    const float ray_min = std::min(z_lo, z_hi), ray_max = std::max(z_lo, z_hi);
    if (ray_max >= scene && ray_min <= scene + thickness_) {
      // The step's t interval; bisect it where the ray crosses the surface (a ray nearly along its
      // own pixel ray images to a single step, and the step alone would place it anywhere on it).
      const float ta = t_at(u_lo), tb = t_at(u_hi);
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

bool Search::clip_to_domain(float& t0, float& t1, int piece) const {
  const auto inside = [&](float t) {
    return target_.camera.project_in_piece(at(t), piece).has_value();
  };
  const bool in0 = inside(t0), in1 = inside(t1);
  if (in0 && in1) return true;
  float seed = in0 ? t0 : t1;
  bool found = in0 || in1;
  for (int k = 1; k < 16 && !found; ++k) {  // both ends out: look for the part between them
    seed = t0 + (t1 - t0) * float(k) / 16.0f;
    found = inside(seed);
  }
  if (!found) return false;
  const auto edge = [&](float in, float out) {
    for (int i = 0; i < 32; ++i) {
      const float mid = 0.5f * (in + out);
      (inside(mid) ? in : out) = mid;
    }
    return in;
  };
  if (!in0) t0 = edge(seed, t0);
  if (!in1) t1 = edge(seed, t1);
  return true;
}

RayOutcome Search::hierarchical(float t0, float t1) {
  // Walks exactly the samples `curve` visits, but tests groups of 2^level of them at once against
  // the min-max pyramid, reading texels only where a group may meet a surface. A group is skipped
  // when every sample in it lies in front of every surface in the cells around it, so no crossing
  // curve could see is skipped: it never misses a hit curve finds, and finds it at the same t.
  RayOutcome out;
  const DepthPyramid& pyr = target_.pyramid;
  const int top = std::min(pyr.level_count() - 1, 6);
  int level = std::min(3, top);
  March m = start(t0, out);
  if (out.hit()) return out;
  float t = t0;
  while (t < t1) {
    if (int(out.steps) >= params_.max_steps) {
      out.reason = EndReason::kOutOfSteps;
      return out;
    }
    ++out.steps;
    if (level > 0 && m.prev.in_domain) {
      glm::vec2 lo = m.prev.pixel, hi = m.prev.pixel;
      float ray_max = m.prev.ray_depth, tt = t;
      bool bounded = true;
      for (int j = 0; j < (1 << level) && tt < t1; ++j) {
        tt = std::min(t1, tt + step_for_pixels(tt, params_.stride_px, t1 - t0));
        const auto ip = target_.camera.project(at(tt));
        if (!ip) {
          bounded = false;
          break;
        }
        lo = glm::min(lo, ip->pixel);
        hi = glm::max(hi, ip->pixel);
        ray_max = std::max(ray_max, ip->depth);
      }
      if (bounded && ray_max < box_min_depth(level, lo - 1.0f, hi + 1.0f)) {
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
    const float next = std::min(t1, t + step_for_pixels(t, params_.stride_px, t1 - t0));
    if (advance(m, t, next, out)) return out;
    t = next;
    level = std::min(1, top);
  }
  return finish(out, m.any_domain, m.rejected);
}

float Search::box_min_depth(int level, glm::vec2 lo, glm::vec2 hi) const {
  const DepthPyramid::Level& L = target_.pyramid.levels[size_t(level)];
  const int x0 = std::max(0, int(std::floor(lo.x)) >> level),
            y0 = std::max(0, int(std::floor(lo.y)) >> level);
  const int x1 = std::min(L.width - 1, int(std::floor(hi.x)) >> level);
  const int y1 = std::min(L.height - 1, int(std::floor(hi.y)) >> level);
  float m = DepthPyramid::kEmptyMin;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) m = std::min(m, target_.pyramid.cell(level, x, y).x);
  return m;
}

RayOutcome Search::run(Method method) {
  if (method == Method::kBillboard) return billboard();
  float t0 = 0, t1 = 0;
  if (!clip(t0, t1)) return {0, glm::vec3(0), 0, EndReason::kMissedBounds, 0};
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

RayOutcome intersect_cpu(Method method, const ImpostorTarget& target, const IntersectParams& params,
                         const Ray& ray) {
  Search search(target, params, ray);
  return search.run(method);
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
