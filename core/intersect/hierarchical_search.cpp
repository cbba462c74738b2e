// The hierarchical method of the CPU reference (shaders/common/pyramid_walk.glsl is its twin).
//
// On cameras whose ray images are lines piece by piece (perspective_dda: the pinhole, the graph
// camera per frustum) it walks the min-max pyramid along each piece's image line, coarse to fine,
// as maximum-mipmap and Hi-Z tracing do. At a cell it bounds the ray's depth over the stretch of
// the line inside the cell (exact from the stretch's ends where the depth is affine in w, see
// Camera::depth_affine_in_w; elsewhere only empty cells are skipped); a cell that is empty, or
// whose [min, max + thickness] that interval cannot meet, is skipped whole, and the walk climbs a
// level; otherwise it descends. The line is
// so cut into tiles (skipped cells and texels) and the march of curve runs over the tiles' ends:
// a probe just inside each end of every texel and of every skipped cell the ray passes behind,
// so curve's crossing test sees every texel boundary and every texel's inside, and a crossing
// curve accepts, which lies in a texel (gap in [0, thickness]), is found and refined alike.
//
// Other cameras (curved rays: the SPOC; the orthographic camera, which declares no projective
// pieces) get the grouped march: curve's own samples, in groups of 2^level tested against the
// pyramid's min, so it finds exactly what curve finds, without the O(log N) walk.
#include <algorithm>
#include <array>
#include <cmath>

#include "intersect/search.h"

namespace occam::detail {

// One projective piece of the ray: its image is the line pixel(u) = a + u (b - a), u in [0, 1],
// along which 1/w and t/w are affine.
template <typename T>
struct Search<T>::SpanLine {
  Vec2<T> a, delta;
  T k0, k1, q0, q1;  // 1/w and t/w at the ends
  int piece;

  T t_at(T u) const { return glm::mix(q0, q1, u) / glm::mix(k0, k1, u); }
  // A depth affine in w, from its values at the ends: (w(u) - w(0)) / (w(1) - w(0)) is
  // u k1 / mix(k0, k1, u).
  T depth_at(T u, T depth_a, T depth_b) const {
    return glm::mix(depth_a, depth_b, u * k1 / glm::mix(k0, k1, u));
  }
  Vec2<T> pixel(T u) const { return a + u * delta; }
};

namespace {

// The part [u0, u1] of the line a + u delta, u in [0, 1], inside [0, w] x [0, h]; false if none.
template <typename T>
bool clip_to_rectangle(Vec2<T> a, Vec2<T> delta, T w, T h, T& u0, T& u1) {
  u0 = 0;
  u1 = 1;
  const T lo[2] = {0, 0}, hi[2] = {w, h};
  for (int axis = 0; axis < 2; ++axis) {
    if (delta[axis] == T(0)) {
      if (a[axis] < lo[axis] || a[axis] > hi[axis]) return false;
      continue;
    }
    T e0 = (lo[axis] - a[axis]) / delta[axis], e1 = (hi[axis] - a[axis]) / delta[axis];
    if (e0 > e1) std::swap(e0, e1);
    u0 = std::max(u0, e0);
    u1 = std::min(u1, e1);
  }
  return u1 > u0;
}

}  // namespace

template <typename T>
BasicRayOutcome<T> Search<T>::hierarchical(T t0, T t1) {
  if (!camera_.caps().perspective_dda) return grouped_march(t0, t1);
  Outcome out;
  March m = start(t0, out);
  if (out.hit()) return out;
  std::array<ProjectiveSpan<T>, Camera<T>::kMaxProjectiveSpans> spans;
  const int count = camera_.projective_spans(origin_, dir_, t0, t1, spans);
  T t_last = t0;
  for (int i = 0; i < count; ++i)
    if (walk_span(spans[size_t(i)], m, t_last, out)) return out;
  return finish(out, m.any_domain, m.rejected);
}

template <typename T>
bool Search<T>::walk_span(const ProjectiveSpan<T>& span, March& m, T& t_last, Outcome& out) {
  T ts0 = span.t_begin, ts1 = span.t_end;
  if (!clip_to_domain(ts0, ts1, span.piece)) return false;
  m.any_domain = true;
  const auto a = camera_.project_in_piece(at(ts0), span.piece);
  const auto b = camera_.project_in_piece(at(ts1), span.piece);
  if (!a || !b) return false;
  const SpanLine line{a->pixel,   b->pixel - a->pixel, T(1) / a->w, T(1) / b->w,
                      ts0 / a->w, ts1 / b->w,          span.piece};
  const DepthPyramid& pyramid = target_.pyramid;
  T u = 0, u_end = 0;
  if (!clip_to_rectangle(line.a, line.delta, T(target_.image.width), T(target_.image.height), u,
                         u_end))
    return false;
  // Where the depth is affine in w (1/w is affine in u), it is monotone along the piece and
  // follows from the ends: the bounds over a cell's stretch are exact. Elsewhere (the graph
  // camera's later legs, whose depth adds polyline lengths) only empty cells are skipped.
  const bool depth_bounds = camera_.depth_affine_in_w(span.piece);
  const T depth_a = a->depth, depth_b = b->depth;
  const T length_px = std::max({std::abs(line.delta.x), std::abs(line.delta.y), T(1)});
  const T nudge = T(device::kWalkNudgePx) / length_px,
          lookup = T(device::kWalkLookupPx) / length_px;
  const int top = pyramid.level_count() - 1;
  const int max_cells = device::kWalkCellsPerStep * params_.max_steps;
  int level = top;
  while (u < u_end) {
    if (int(out.cells) >= max_cells) {
      out.reason = EndReason::kOutOfSteps;
      return true;
    }
    ++out.cells;
    const DepthPyramid::Level& L = pyramid.levels[size_t(level)];
    // The cell holding the line just past u, and where the line leaves it.
    const Vec2<T> p = line.pixel(u + lookup);
    const int cx = std::clamp(int(std::floor(p.x)) >> level, 0, L.width - 1);
    const int cy = std::clamp(int(std::floor(p.y)) >> level, 0, L.height - 1);
    T u_exit = u_end;
    const T size = T(1 << level);
    if (line.delta.x != T(0))
      u_exit = std::min(u_exit, (T(cx + (line.delta.x > 0)) * size - line.a.x) / line.delta.x);
    if (line.delta.y != T(0))
      u_exit = std::min(u_exit, (T(cy + (line.delta.y > 0)) * size - line.a.y) / line.delta.y);
    u_exit = std::min(u_end, std::max(u_exit, u + lookup));
    const glm::vec2 cell = pyramid.cell(level, cx, cy);
    bool in_front = cell.x > cell.y, behind = false;  // empty cells lie behind nothing
    if (!in_front && depth_bounds) {
      const T z0 = line.depth_at(u, depth_a, depth_b), z1 = line.depth_at(u_exit, depth_a, depth_b);
      // Float depths from the line and from a probe's projection differ by rounding.
      const T margin = T(device::kWalkDepthMargin) * std::max(z0, z1);
      in_front = std::max(z0, z1) + margin < T(cell.x);
      behind = std::min(z0, z1) - margin > T(cell.y) + thickness_;
    }
    if (in_front) {
      // Every point of the stretch is in front of every surface here: curve's samples in it
      // see gap < 0, so one such sample at its end stands for them all.
      m.prev = Probe<T>{true, true, T(0), kNoSurface<T>, 0u, line.pixel(u_exit)};
      t_last = line.t_at(std::max(u, u_exit - nudge));
      u = u_exit;
      level = std::min(level + 1, top);
      continue;
    }
    if (level > 0 && !behind) {
      --level;
      continue;
    }
    // A texel, or a cell the ray passes behind (its crossings are rejected, but a texel boundary
    // at either end may still be a crossing): march over its ends.
    if (march_tile(line, u, u_exit, m, t_last, out)) return true;
    u = u_exit;
    if (behind) level = std::min(level + 1, top);
  }
  return false;
}

template <typename T>
bool Search<T>::march_tile(const SpanLine& line, T u0, T u1, March& m, T& t_last, Outcome& out) {
  const T length_px = std::max({std::abs(line.delta.x), std::abs(line.delta.y), T(1)});
  const T inset = std::min(T(device::kWalkNudgePx) / length_px, T(0.25) * (u1 - u0));
  for (const T u : {u0 + inset, u1 - inset}) {
    if (int(out.steps) >= params_.max_steps) {
      out.reason = EndReason::kOutOfSteps;
      return true;
    }
    ++out.steps;
    const T t = line.t_at(u);
    if (advance(m, t_last, t, out)) return true;
    t_last = t;
  }
  return false;
}

template <typename T>
BasicRayOutcome<T> Search<T>::grouped_march(T t0, T t1) {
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
      if (bounded && ray_max < box_min_depth(level, lo - T(1.0), hi + T(1.0), out)) {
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
T Search<T>::box_min_depth(int level, Vec2<T> lo, Vec2<T> hi, Outcome& out) const {
  const DepthPyramid::Level& L = target_.pyramid.levels[size_t(level)];
  const int x0 = std::max(0, int(std::floor(lo.x)) >> level),
            y0 = std::max(0, int(std::floor(lo.y)) >> level);
  const int x1 = std::min(L.width - 1, int(std::floor(hi.x)) >> level);
  const int y1 = std::min(L.height - 1, int(std::floor(hi.y)) >> level);
  T m = DepthPyramid::kEmptyMin;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      ++out.cells;
      m = std::min(m, T(target_.pyramid.cell(level, x, y).x));
    }
  return m;
}

template BasicRayOutcome<float> Search<float>::hierarchical(float, float);
template BasicRayOutcome<double> Search<double>::hierarchical(double, double);

}  // namespace occam::detail
