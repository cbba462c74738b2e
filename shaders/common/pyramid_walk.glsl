// GPU twin of core/intersect/hierarchical_search.cpp: the walk of the min-max pyramid along the
// image line of each projective piece of the ray, and the grouped march for curved rays. Keep
// the two texts in step; read the reasons there.

// One projective piece's image line: pixel(u) = a + u delta, 1/w and t/w affine in u.
struct SpanLine {
  vec2 a, delta;
  float k0, k1, q0, q1;
};

float line_t(SpanLine l, float u) { return mix(l.q0, l.q1, u) / mix(l.k0, l.k1, u); }

// The part [u0, u1] of the line inside [0, width] x [0, height]; false if none.
bool clip_to_rectangle(vec2 a, vec2 delta, vec2 size, out float u0, out float u1) {
  u0 = 0.0;
  u1 = 1.0;
  for (int axis = 0; axis < 2; ++axis) {
    if (delta[axis] == 0.0) {
      if (a[axis] < 0.0 || a[axis] > size[axis]) return false;
      continue;
    }
    float e0 = (0.0 - a[axis]) / delta[axis], e1 = (size[axis] - a[axis]) / delta[axis];
    u0 = max(u0, min(e0, e1));
    u1 = min(u1, max(e0, e1));
  }
  return u1 > u0;
}

// Curve's march over a tile's ends; true when the search ends (a hit, or out of steps).
bool march_tile(SpanLine l, float u0, float u1, inout Probe prev, inout bool any_domain,
                inout bool rejected, inout float t_last, inout Outcome o) {
  float length_px = max(max(abs(l.delta.x), abs(l.delta.y)), 1.0);
  float inset = min(kWalkNudgePx / length_px, 0.25 * (u1 - u0));
  for (int k = 0; k < 2; ++k) {
    if (o.steps >= search.max_steps) {
      o.reason = kOutOfSteps;
      return true;
    }
    o.steps++;
    float t = line_t(l, k == 0 ? u0 + inset : u1 - inset);
    if (advance(prev, any_domain, rejected, t_last, t, o)) return true;
    t_last = t;
  }
  return false;
}

// One projective piece of the ray; true when the search ends in it.
bool walk_span(vec3 span, inout Probe prev, inout bool any_domain, inout bool rejected,
               inout float t_last, inout Outcome o) {
  float ts0 = span.x, ts1 = span.y;
  int piece = int(span.z);
  if (!clip_span_to_domain(ts0, ts1, piece)) return false;
  any_domain = true;
  vec2 pa, pb;
  float wa, wb, da, db;
  bool ok_a = cam_project_in_piece(ray_at(ts0), piece, pa, wa, da);
  bool ok_b = cam_project_in_piece(ray_at(ts1), piece, pb, wb, db);
  if (!ok_a || !ok_b) return false;
  SpanLine l = SpanLine(pa, pb - pa, 1.0 / wa, 1.0 / wb, ts0 / wa, ts1 / wb);
  float u, u_end;
  if (!clip_to_rectangle(l.a, l.delta, vec2(search.width, search.height), u, u_end)) return false;
  bool depth_bounds = cam_depth_affine_in_w(piece);
  float length_px = max(max(abs(l.delta.x), abs(l.delta.y)), 1.0);
  float nudge = kWalkNudgePx / length_px, lookup = kWalkLookupPx / length_px;
  int top = int(search.levels) - 1;
  uint max_cells = uint(kWalkCellsPerStep) * search.max_steps;
  int level = top;
  while (u < u_end) {
    if (o.cells >= max_cells) {
      o.reason = kOutOfSteps;
      return true;
    }
    o.cells++;
    PyramidLevelBlock L = pyramid_levels[level];
    vec2 p = l.a + (u + lookup) * l.delta;
    int cx = clamp(int(floor(p.x)) >> level, 0, int(L.width) - 1);
    int cy = clamp(int(floor(p.y)) >> level, 0, int(L.height) - 1);
    float u_exit = u_end;
    float size = float(1 << level);
    if (l.delta.x != 0.0)
      u_exit = min(u_exit, (float(cx + (l.delta.x > 0.0 ? 1 : 0)) * size - l.a.x) / l.delta.x);
    if (l.delta.y != 0.0)
      u_exit = min(u_exit, (float(cy + (l.delta.y > 0.0 ? 1 : 0)) * size - l.a.y) / l.delta.y);
    u_exit = min(u_end, max(u_exit, u + lookup));
    vec2 cell = pyramid[L.offset + uint(cy) * L.width + uint(cx)];
    bool in_front = cell.x > cell.y, behind = false;
    if (!in_front && depth_bounds) {
      float z0 = mix(da, db, u * l.k1 / mix(l.k0, l.k1, u));
      float z1 = mix(da, db, u_exit * l.k1 / mix(l.k0, l.k1, u_exit));
      float margin = kWalkDepthMargin * max(z0, z1);
      in_front = max(z0, z1) + margin < cell.x;
      behind = min(z0, z1) - margin > cell.y + search.thickness;
    }
    if (in_front) {
      prev.in_domain = true;
      prev.in_image = true;
      prev.ray_depth = 0.0;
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
    if (march_tile(l, u, u_exit, prev, any_domain, rejected, t_last, o)) return true;
    u = u_exit;
    if (behind) level = min(level + 1, top);
  }
  return false;
}

float pyramid_box_min(int level, vec2 lo, vec2 hi, inout Outcome o) {
  PyramidLevelBlock L = pyramid_levels[level];
  int x0 = max(0, int(floor(lo.x)) >> level), y0 = max(0, int(floor(lo.y)) >> level);
  int x1 = min(int(L.width) - 1, int(floor(hi.x)) >> level), y1 = min(int(L.height) - 1, int(floor(hi.y)) >> level);
  float m = kEmptyMin;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      o.cells++;
      m = min(m, pyramid[L.offset + uint(y) * L.width + uint(x)].x);
    }
  return m;
}

// Walks curve's samples, testing groups of 2^level against the pyramid (see
// hierarchical_search.cpp).
Outcome grouped_march(float t0, float t1) {
  Outcome o = new_outcome();
  int top = min(int(search.levels) - 1, 6);
  int level = min(3, top);
  Probe prev = probe(t0);
  if (enters_through_surface(prev, t0, o)) return o;
  bool any_domain = prev.in_domain, rejected = false;
  float t = t0;
  while (t < t1) {
    if (o.steps >= search.max_steps) {
      o.reason = kOutOfSteps;
      return o;
    }
    o.steps++;
    if (level > 0 && prev.in_domain) {
      vec2 lo = prev.pixel, hi = prev.pixel;
      float ray_max = prev.ray_depth, tt = t;
      bool bounded = true;
      for (int j = 0; j < (1 << level) && tt < t1; ++j) {
        tt = min(t1, tt + step_for_pixels(tt, search.stride_px, t1 - t0));
        vec2 pixel;
        float depth;
        if (!cam_project(ray_at(tt), pixel, depth)) {
          bounded = false;
          break;
        }
        lo = min(lo, pixel);
        hi = max(hi, pixel);
        ray_max = max(ray_max, depth);
      }
      if (bounded && ray_max < pyramid_box_min(level, lo - 1.0, hi + 1.0, o)) {
        prev = probe(tt);
        any_domain = true;
        t = tt;
        level = min(level + 1, top);
      } else {
        level--;
      }
      continue;
    }
    float next = min(t1, t + step_for_pixels(t, search.stride_px, t1 - t0));
    if (advance(prev, any_domain, rejected, t, next, o)) return o;
    t = next;
    level = min(1, top);
  }
  return finish(o, any_domain, rejected);
}

Outcome hierarchical(float t0, float t1) {
  if (search.walk == kWalkGrouped) return grouped_march(t0, t1);
  Outcome o = new_outcome();
  Probe prev = probe(t0);
  if (enters_through_surface(prev, t0, o)) return o;
  bool any_domain = prev.in_domain, rejected = false;
  float t_last = t0;
  vec3 spans[CAM_MAX_SPANS];
  int count = cam_projective_spans(g_origin, g_dir, t0, t1, spans);
  for (int i = 0; i < count; ++i)
    if (walk_span(spans[i], prev, any_domain, rejected, t_last, o)) return o;
  return finish(o, any_domain, rejected);
}
