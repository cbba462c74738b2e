#include "intersect/cpu_intersect.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "intersect/search.h"

namespace occam {
namespace detail {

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
BasicRayOutcome<T> Search<T>::run(Method method) {
  Outcome out = answer(method);
  out.cells += out.steps;  // each step reads one texel; hierarchical counted its pyramid cells
  return out;
}

template <typename T>
BasicRayOutcome<T> Search<T>::answer(Method method) {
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

}  // namespace detail

template <typename T>
BasicRayOutcome<T> intersect_cpu_in(Method method, const ImpostorTarget& target,
                                    const Camera<T>& camera, const IntersectParams& params,
                                    const Ray& ray) {
  return detail::Search<T>(target, camera, params, ray).run(method);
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
