// The hierarchical method, in the dialect of device_dialect.h (included by impostor_search.glsl,
// so compiled for the GPU and included by the CPU reference alike).
//
// On cameras whose ray images are lines piece by piece (perspective_dda: the pinhole, the
// orthographic camera, the graph camera per frustum; walk == kWalkLines) it walks the
// min-max pyramid along each piece's image line, coarse to fine, as maximum-mipmap and Hi-Z
// tracing do. At a cell it bounds the
// ray's depth over the stretch of the line inside the cell (exact from the stretch's ends where
// the depth is affine in w, see Camera::depth_affine_in_w; elsewhere only empty cells are
// skipped); a cell that is empty, or whose [min, max + thickness] that interval cannot meet, is
// skipped whole, and the walk climbs a level; otherwise it descends. The line is so cut into
// tiles (skipped cells and texels) and the march of curve runs over the tiles' ends: a probe
// just inside each end of every texel and of every skipped cell the ray passes behind, so
// curve's crossing test sees every texel boundary and every texel's inside, and a crossing
// curve accepts, which lies in a texel (gap in [0, thickness]), is found and refined alike; one
// past a texel's last probe, before its exit, is found by crossing_before_exit.
//
// Cameras that bound stretches of a ray (CameraCaps::stretch_bound: the SPOC) are walked
// stretch by stretch (stretch_walk.glsl). Others (curved ray images without a bound, such as a
// fisheye's) get the grouped march: curve's own samples, in groups of 2^level tested against the
// pyramid's min, so it finds exactly what curve finds, without the O(log N) walk.

// One projective piece's image line: pixel(u) = a + u delta, u in [0, 1], along which 1/w and
// t/w are affine (k and q: their values at the ends).
struct SpanLine {
  vec2 a, delta;
  real k0, k1, q0, q1;
};

real line_t(SpanLine l, real u) { return mix(l.q0, l.q1, u) / mix(l.k0, l.k1, u); }

// A depth affine in w, from its values at the ends: (w(u) - w(0)) / (w(1) - w(0)) is
// u k1 / mix(k0, k1, u).
real line_depth(SpanLine l, real u, real depth_a, real depth_b) {
  return mix(depth_a, depth_b, u * l.k1 / mix(l.k0, l.k1, u));
}

// The part [u0, u1] of the line inside [0, width] x [0, height]; false if none.
bool clip_to_rectangle(vec2 a, vec2 delta, vec2 size, OUT(real) u0, OUT(real) u1) {
  u0 = real(0);
  u1 = real(1);
  for (int axis = 0; axis < 2; ++axis) {
    if (delta[axis] == real(0)) {
      if (a[axis] < real(0) || a[axis] > size[axis]) return false;
      continue;
    }
    real e0 = (real(0) - a[axis]) / delta[axis], e1 = (size[axis] - a[axis]) / delta[axis];
    u0 = max(u0, min(e0, e1));
    u1 = min(u1, max(e0, e1));
  }
  return u1 > u0;
}

// Curve's march over a tile's ends; true when the search ends (a hit, or out of steps).
bool march_tile(SpanLine l, real u0, real u1, INOUT(Probe) prev, INOUT(bool) any_domain,
                INOUT(bool) rejected, INOUT(real) t_last, INOUT(Outcome) o) {
  real length_px = max(max(abs(l.delta.x), abs(l.delta.y)), real(1));
  real inset = min(kWalkNudgePx / length_px, real(0.25) * (u1 - u0));
  for (int k = 0; k < 2; ++k) {
    if (o.steps >= search.max_steps) {
      o.reason = kOutOfSteps;
      return true;
    }
    o.steps++;
    real t = line_t(l, k == 0 ? u0 + inset : u1 - inset);
    if (advance_seeing_slivers(prev, any_domain, rejected, t_last, t, o)) return true;
    t_last = t;
  }
  return false;
}

// Whether the ray meets the depth of the last probe's texel between that probe and u_past, just
// past the texel's end u. The probe at u_past is made only where the line's depth at u, z_at_u
// (an upper bound where the line does not give the depth), can reach that depth.
bool sliver_before(SpanLine l, real u_past, real z_at_u, Probe prev, real t_last,
                   INOUT(Outcome) o) {
  if (!prev.in_image || prev.gap == kNoSurface || !(prev.gap < real(0))) return false;
  real stored = prev.ray_depth - prev.gap;
  if (z_at_u + kWalkDepthMargin * abs(z_at_u) < stored) return false;
  real t_past = line_t(l, u_past);
  return crossing_before_exit(prev, probe(t_past), t_last, t_past, o);
}

// One projective piece of the ray; true when the search ends in it.
bool walk_span(vec3 span, INOUT(Probe) prev, INOUT(bool) any_domain, INOUT(bool) rejected,
               INOUT(real) t_last, INOUT(Outcome) o) {
  real ts0 = span.x, ts1 = span.y;
  int piece = int(span.z);
  if (!clip_span_to_domain(ts0, ts1, piece)) return false;
  any_domain = true;
  vec2 pa, pb;
  real wa, wb, da, db;
  bool ok_a = cam_project_in_piece(ray_at(ts0), piece, pa, wa, da);
  bool ok_b = cam_project_in_piece(ray_at(ts1), piece, pb, wb, db);
  if (!ok_a || !ok_b) return false;
  SpanLine l;
  l.a = pa;
  l.delta = pb - pa;
  l.k0 = real(1) / wa;
  l.k1 = real(1) / wb;
  l.q0 = ts0 / wa;
  l.q1 = ts1 / wb;
  real u, u_end;
  if (!clip_to_rectangle(l.a, l.delta, vec2(search.width, search.height), u, u_end)) return false;
  // Where the depth is affine in w (1/w is affine in u), it is monotone along the piece and
  // follows from the ends: the bounds over a cell's stretch are exact. Elsewhere (the graph
  // camera's later legs, whose depth adds polyline lengths) only empty cells are skipped.
  bool depth_bounds = cam_depth_affine_in_w(piece);
  real length_px = max(max(abs(l.delta.x), abs(l.delta.y)), real(1));
  real nudge = kWalkNudgePx / length_px, lookup = kWalkLookupPx / length_px;
  int top = int(search.levels) - 1;
  uint max_cells = uint(kWalkCellsPerStep) * search.max_steps;
  int level = top;
  while (u < u_end) {
    if (o.cells >= max_cells) {
      o.reason = kOutOfSteps;
      return true;
    }
    o.cells++;
    // The cell holding the line just past u, and where the line leaves it.
    vec2 p = l.a + (u + lookup) * l.delta;
    int cx = clamp(int(floor(p.x)) >> level, 0, pyramid_width(level) - 1);
    int cy = clamp(int(floor(p.y)) >> level, 0, pyramid_height(level) - 1);
    real u_exit = u_end;
    real size = real(1 << level);
    if (l.delta.x != real(0))
      u_exit = min(u_exit, (real(cx + (l.delta.x > real(0) ? 1 : 0)) * size - l.a.x) / l.delta.x);
    if (l.delta.y != real(0))
      u_exit = min(u_exit, (real(cy + (l.delta.y > real(0) ? 1 : 0)) * size - l.a.y) / l.delta.y);
    u_exit = min(u_end, max(u_exit, u + lookup));
    vec2 cell = pyramid_cell(level, cx, cy);
    bool in_front = cell.x > cell.y, behind = false;  // empty cells lie behind nothing
    if (!in_front && depth_bounds) {
      real z0 = line_depth(l, u, da, db), z1 = line_depth(l, u_exit, da, db);
      // Float depths from the line and from a probe's projection differ by rounding.
      real margin = kWalkDepthMargin * max(z0, z1);
      in_front = max(z0, z1) + margin < cell.x;
      behind = min(z0, z1) - margin > cell.y + search.thickness;
    }
    if (in_front) {
      // The texel of the last probe ends at u: first the sliver past that probe, then every
      // point of the stretch is in front of every surface here: curve's samples in it see
      // gap < 0, so one such sample at its end stands for them all.
      real z_at_u = depth_bounds ? line_depth(l, u, da, db) : real(kEmptyMin);
      if (sliver_before(l, min(u_exit, u + nudge), z_at_u, prev, t_last, o)) return true;
      prev.in_domain = true;
      prev.in_image = true;
      prev.ray_depth = real(0);
      prev.gap = kNoSurface;
      prev.texel = 0u;
      prev.pixel = l.a + u_exit * l.delta;
      t_last = line_t(l, max(u, u_exit - nudge));
      u = u_exit;
      level = min(level + 1, top);
      continue;
    }
    if (level > 0 && !behind) {
      level--;
      continue;
    }
    // A texel, or a cell the ray passes behind (its crossings are rejected, but a texel boundary
    // at either end may still be a crossing): march over its ends.
    if (march_tile(l, u, u_exit, prev, any_domain, rejected, t_last, o)) return true;
    u = u_exit;
    if (behind) level = min(level + 1, top);
  }
  // The sliver of the last texel, up to the span's end (curve's last sample, at the bounding
  // sphere's exit) or just past the image's edge.
  real z_at_end = depth_bounds ? line_depth(l, u_end, da, db) : real(kEmptyMin);
  return sliver_before(l, min(real(1), u_end + nudge), z_at_end, prev, t_last, o);
}

// The least min and greatest max depth of the level's cells that the pixel box [lo, hi] touches
// (kEmptyMin and kEmptyMax where it touches none, or only empty cells).
vec2 pyramid_box_range(int level, vec2 lo, vec2 hi, INOUT(Outcome) o) {
  // Clamped first, so a box far off the image converts to int without overflow.
  vec2 size = vec2(real(search.width), real(search.height));
  lo = clamp(lo, vec2(real(-1)), size + real(1));
  hi = clamp(hi, vec2(real(-1)), size + real(1));
  int x0 = max(0, int(floor(lo.x)) >> level), y0 = max(0, int(floor(lo.y)) >> level);
  int x1 = min(pyramid_width(level) - 1, int(floor(hi.x)) >> level);
  int y1 = min(pyramid_height(level) - 1, int(floor(hi.y)) >> level);
  vec2 m = vec2(kEmptyMin, kEmptyMax);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      o.cells++;
      vec2 cell = pyramid_cell(level, x, y);
      m = vec2(min(m.x, cell.x), max(m.y, cell.y));
    }
  return m;
}

// Walks exactly the samples curve visits, but tests groups of 2^level of them at once against
// the min-max pyramid, reading texels only where a group may meet a surface. A group is skipped
// when every sample in it lies in front of every surface in the cells around it, so no crossing
// curve could see is skipped: it never misses a hit curve finds, and finds it at the same t.
Outcome grouped_march(real t0, real t1) {
  Outcome o = new_outcome();
  int top = min(int(search.levels) - 1, 6);
  int level = min(3, top);
  Probe prev = probe(t0);
  if (enters_through_surface(prev, t0, o)) return o;
  bool any_domain = prev.in_domain, rejected = false;
  real t = t0;
  while (t < t1) {
    if (o.steps >= search.max_steps) {
      o.reason = kOutOfSteps;
      return o;
    }
    o.steps++;
    if (level > 0 && prev.in_domain) {
      vec2 lo = prev.pixel, hi = prev.pixel;
      real ray_max = prev.ray_depth, tt = t;
      bool bounded = true;
      for (int j = 0; j < (1 << level) && tt < t1; ++j) {
        tt = min(t1, tt + step_for_pixels(tt, search.stride_px, t1 - t0));
        vec2 pixel;
        real depth;
        if (!cam_project(ray_at(tt), pixel, depth)) {
          bounded = false;
          break;
        }
        lo = min(lo, pixel);
        hi = max(hi, pixel);
        ray_max = max(ray_max, depth);
      }
      if (bounded && ray_max < pyramid_box_range(level, lo - real(1), hi + real(1), o).x) {
        prev = probe(tt);
        any_domain = true;
        t = tt;
        level = min(level + 1, top);
      } else {
        level--;
      }
      continue;
    }
    // Level 0: one step of curve.
    real next = min(t1, t + step_for_pixels(t, search.stride_px, t1 - t0));
    if (advance(prev, any_domain, rejected, t, next, o)) return o;
    t = next;
    level = min(1, top);
  }
  return finish(o, any_domain, rejected);
}

#include "stretch_walk.glsl"

Outcome hierarchical(uint walk, real t0, real t1) {
  if (walk == kWalkGrouped) return grouped_march(t0, t1);
  if (walk == kWalkStretches) return stretch_walk(t0, t1);
  Outcome o = new_outcome();
  Probe prev = probe(t0);
  if (enters_through_surface(prev, t0, o)) return o;
  bool any_domain = prev.in_domain, rejected = false;
  real t_last = t0;
  vec3 spans[CAM_MAX_SPANS];
  int count = cam_projective_spans(g_origin, g_dir, t0, t1, spans);
  for (int i = 0; i < count; ++i)
    if (walk_span(spans[i], prev, any_domain, rejected, t_last, o)) return o;
  return finish(o, any_domain, rejected);
}
