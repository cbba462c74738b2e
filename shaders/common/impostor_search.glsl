// GPU twin of core/intersect/cpu_intersect.cpp: the search methods over one impostor, written
// against the camera functions of camera.glsl. Keep the two texts in step; the tests hold the
// answers to each other. The method and end-reason numbers and kNoSurface come from
// device_interface.h.

struct Probe {
  bool in_domain;
  bool in_image;
  float ray_depth;
  float gap;
  uint texel;
  vec2 pixel;
};

struct Outcome {
  float t;
  vec3 position;
  uint texel;
  uint reason;
  uint steps;
  uint cells;  // pyramid cells tested; the caller adds one texel per step (cpu_intersect.cpp)
};

vec3 g_origin;
vec3 g_dir;

vec3 ray_at(float t) { return g_origin + t * g_dir; }

Probe probe(float t) {
  Probe p;
  p.in_domain = false;
  p.in_image = false;
  p.ray_depth = 0.0;
  p.gap = kNoSurface;
  p.texel = 0u;
  vec2 pixel;
  float depth;
  if (!cam_project(ray_at(t), pixel, depth)) return p;
  p.in_domain = true;
  p.ray_depth = depth;
  p.pixel = pixel;
  ivec2 xy = ivec2(floor(pixel));
  if (xy.x < 0 || xy.y < 0 || xy.x >= int(search.width) || xy.y >= int(search.height)) return p;
  p.in_image = true;
  p.texel = uint(xy.y) * search.width + uint(xy.x);
  float stored = impostor_depth[p.texel];
  if (stored >= 0.0) p.gap = depth - stored;  // negative: empty
  return p;
}

bool crossing(Probe a, Probe b) { return a.in_image && b.in_image && a.gap < 0.0 && b.gap >= 0.0; }

bool refine(float ta, float tb, inout Outcome o) {
  for (uint i = 0u; i < search.refine_steps; ++i) {
    float tm = 0.5 * (ta + tb);
    Probe m = probe(tm);
    o.steps++;
    if (m.in_image && m.gap >= 0.0) tb = tm;
    else ta = tm;
  }
  Probe e = probe(tb);
  if (!e.in_image || e.gap < 0.0 || e.gap > search.thickness) return false;
  o.t = tb;
  o.position = ray_at(tb);
  o.texel = e.texel;
  o.reason = kHit;
  return true;
}

Outcome finish(Outcome o, bool any_domain, bool rejected) {
  if (o.reason == kHit || o.reason == kOutOfSteps) return o;
  o.reason = rejected ? kRejected : (any_domain ? kLeftImage : kOutsideDomain);
  return o;
}

// One step of a march: probe `to`, refine a crossing from `from`. True when a hit was accepted.
bool advance(inout Probe prev, inout bool any_domain, inout bool rejected, float from, float to, inout Outcome o) {
  Probe cur = probe(to);
  any_domain = any_domain || cur.in_domain;
  if (crossing(prev, cur)) {
    if (refine(from, to, o)) return true;
    rejected = true;
  }
  prev = cur;
  return false;
}

// The first probe of a march, at the bounding sphere's entry: a ray that enters already behind
// its texel's stored depth, within the thickness, met the surface there (see cpu_intersect.cpp).
bool enters_through_surface(Probe first, float t0, inout Outcome o) {
  if (!first.in_image || first.gap < 0.0 || first.gap > search.thickness) return false;
  o.t = t0;
  o.position = ray_at(t0);
  o.texel = first.texel;
  o.reason = kHit;
  o.steps = 1u;
  return true;
}

float step_for_pixels(float t, float pixels, float span) {
  float speed;
  float min_step = span * 1e-5;
  if (!cam_ray_speed(ray_at(t), g_dir, speed) || !(speed > 0.0)) return max(min_step, span / float(search.max_steps));
  return clamp(pixels / speed, min_step, span);
}

Outcome new_outcome() {
  Outcome o;
  o.t = 0.0;
  o.position = vec3(0.0);
  o.texel = 0u;
  o.reason = kLeftImage;
  o.steps = 0u;
  o.cells = 0u;
  return o;
}

bool clip_to_bounds(out float t0, out float t1) {
  vec3 oc = g_origin - search.bounds.xyz;
  float b = dot(oc, g_dir);
  float c = dot(oc, oc) - search.bounds.w * search.bounds.w;
  float disc = b * b - c;
  t0 = 0.0;
  t1 = 0.0;
  if (disc < 0.0) return false;
  float s = sqrt(disc);
  t0 = max(-b - s, 1e-5 * search.bounds.w);
  t1 = -b + s;
  return t1 > t0;
}

Outcome billboard() {
  Outcome o = new_outcome();
  o.steps = 1u;
  float denom = dot(search.billboard.xyz, g_dir);
  float t = (search.billboard.w - dot(search.billboard.xyz, g_origin)) / denom;
  if (!(abs(denom) > 1e-8) || !(t > 0.0)) {
    o.reason = kMissedBounds;
    return o;
  }
  Probe p = probe(t);
  if (!p.in_domain) o.reason = kOutsideDomain;
  else if (!p.in_image || impostor_depth[p.texel] < 0.0) o.reason = kLeftImage;
  else {
    o.t = t;
    o.position = ray_at(t);
    o.texel = p.texel;
    o.reason = kHit;
  }
  return o;
}

Outcome linear_binary(float t0, float t1) {
  Outcome o = new_outcome();
  Probe first = probe(t0), last = probe(t1);
  if (enters_through_surface(first, t0, o)) return o;
  int n = int(search.max_steps);
  if (first.in_domain && last.in_domain)
    n = clamp(int(ceil(length(last.pixel - first.pixel) / search.stride_px)), 1, int(search.max_steps));
  Probe prev = first;
  bool any_domain = first.in_domain, rejected = false;
  for (int i = 1; i <= n; ++i) {
    o.steps++;
    if (advance(prev, any_domain, rejected, t0 + (t1 - t0) * float(i - 1) / float(n), t0 + (t1 - t0) * float(i) / float(n), o))
      return o;
  }
  return finish(o, any_domain, rejected);
}

Outcome curve(float t0, float t1) {
  Outcome o = new_outcome();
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
    float next = min(t1, t + step_for_pixels(t, search.stride_px, t1 - t0));
    if (advance(prev, any_domain, rejected, t, next, o)) return o;
    t = next;
  }
  return finish(o, any_domain, rejected);
}

#ifndef CAM_PROJECTIVE_PIECES
// Cameras of one projective piece whose depth is its divisor w (the pinhole).
#define CAM_MAX_SPANS 1
int cam_projective_spans(vec3 origin, vec3 dir, float t0, float t1, out vec3 spans[CAM_MAX_SPANS]) {
  spans[0] = vec3(t0, t1, 0.0);
  return 1;
}

bool cam_project_in_piece(vec3 x, int piece, out vec2 pixel, out float w, out float depth) {
  bool ok = cam_project(x, pixel, depth);
  w = depth;
  return ok;
}

// Whether depth is affine in w on the piece (Camera::depth_affine_in_w): here it is w.
bool cam_depth_affine_in_w(int piece) { return true; }
#endif

// The ray's depth a fraction u along a dda span's image.
float dda_depth_at(float u, float k0, float k1, float q0, float q1, int piece) {
#ifdef CAM_PROJECTIVE_PIECES
  vec2 pixel;
  float w, depth;
  if (!cam_project_in_piece(ray_at(mix(q0, q1, u) / mix(k0, k1, u)), piece, pixel, w, depth))
    return kNoSurface;
  return depth;
#else
  return 1.0 / mix(k0, k1, u);
#endif
}

bool in_piece_domain(float t, int piece) {
  vec2 pixel;
  float w, depth;
  return cam_project_in_piece(ray_at(t), piece, pixel, w, depth);
}

// Bisects for the domain's edge between a point inside it and one outside.
float domain_edge(float inside, float outside, int piece) {
  for (int i = 0; i < 32; ++i) {
    float mid = 0.5 * (inside + outside);
    if (in_piece_domain(mid, piece)) inside = mid;
    else outside = mid;
  }
  return inside;
}

// Shrinks [t0, t1] to the part inside the camera's domain (see cpu_intersect.cpp).
bool clip_span_to_domain(inout float t0, inout float t1, int piece) {
  bool in0 = in_piece_domain(t0, piece), in1 = in_piece_domain(t1, piece);
  if (in0 && in1) return true;
  float seed = in0 ? t0 : t1;
  bool found = in0 || in1;
  for (int k = 1; k < 16 && !found; ++k) {
    seed = t0 + (t1 - t0) * float(k) / 16.0;
    found = in_piece_domain(seed, piece);
  }
  if (!found) return false;
  if (!in0) t0 = domain_edge(seed, t0, piece);
  if (!in1) t1 = domain_edge(seed, t1, piece);
  return true;
}

// One stretch of the ray inside one projective piece; true when the search ends in it.
bool dda_span(vec3 span, inout Outcome o, inout bool any_domain) {
  float t0 = span.x, t1 = span.y;
  int piece = int(span.z);
  vec2 pa, pb;
  float wa, wb, da, db;
  if (!clip_span_to_domain(t0, t1, piece)) return false;
  any_domain = true;
  bool ok_a = cam_project_in_piece(ray_at(t0), piece, pa, wa, da);
  bool ok_b = cam_project_in_piece(ray_at(t1), piece, pb, wb, db);
  if (!ok_a || !ok_b) return false;
  float k0 = 1.0 / wa, k1 = 1.0 / wb;
  float q0 = t0 * k0, q1 = t1 * k1;
  vec2 delta = pb - pa;
  int n = max(1, int(ceil(max(abs(delta.x), abs(delta.y)) / search.stride_px)));
  for (int i = 0; i <= n; ++i) {
    if (o.steps >= search.max_steps) {
      o.reason = kOutOfSteps;
      return true;
    }
    o.steps++;
    float s = float(i) / float(n);
    ivec2 xy = ivec2(floor(pa + s * delta));
    if (xy.x < 0 || xy.y < 0 || xy.x >= int(search.width) || xy.y >= int(search.height)) continue;
    uint texel = uint(xy.y) * search.width + uint(xy.x);
    float scene = impostor_depth[texel];
    if (scene < 0.0) continue;
    float half_step = 0.5 / float(n);
    float u_lo = max(0.0, s - half_step), u_hi = min(1.0, s + half_step);
    float z_lo = dda_depth_at(u_lo, k0, k1, q0, q1, piece);
    float z_hi = dda_depth_at(u_hi, k0, k1, q0, q1, piece);
    if (max(z_lo, z_hi) >= scene && min(z_lo, z_hi) <= scene + search.thickness) {
      float ta = mix(q0, q1, u_lo) / mix(k0, k1, u_lo);
      float tb = mix(q0, q1, u_hi) / mix(k0, k1, u_hi);
      if (probe(ta).gap < 0.0 && refine(ta, tb, o)) return true;
      o.t = mix(q0, q1, s) / mix(k0, k1, s);
      o.position = ray_at(o.t);
      o.texel = texel;
      o.reason = kHit;
      return true;
    }
  }
  return false;
}

// Perspective-correct DDA on each stretch of the ray inside one projective piece.
Outcome dda(float t0, float t1) {
  Outcome o = new_outcome();
  vec3 spans[CAM_MAX_SPANS];
  int count = cam_projective_spans(g_origin, g_dir, t0, t1, spans);
  bool any_domain = false;
  for (int i = 0; i < count; ++i)
    if (dda_span(spans[i], o, any_domain)) return o;
  return finish(o, any_domain, false);
}

#include "common/pyramid_walk.glsl"

Outcome run_search(uint method, vec3 origin, vec3 dir) {
  g_origin = origin;
  g_dir = dir;
  if (method == kBillboard) return billboard();
  float t0, t1;
  if (!clip_to_bounds(t0, t1)) {
    Outcome o = new_outcome();
    o.reason = kMissedBounds;
    return o;
  }
  if (method == kLinearBinary) return linear_binary(t0, t1);
  if (method == kCurve) return curve(t0, t1);
  if (method == kDda) return dda(t0, t1);
  return hierarchical(t0, t1);
}
