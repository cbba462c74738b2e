// Single-pole occlusion camera (cameras/spoc/spoc.h has the model), in the dialect of
// device_dialect.h: its kernels compile this text and the C++ camera includes it (SpocMath), so
// its math is written once. What only the kernels run sits outside __cplusplus.
#ifndef OCCAM_CAMERA_GLSL
#define OCCAM_CAMERA_GLSL

#ifndef __cplusplus
#include "device_interface.h"
#include "device_dialect.h"

layout(std140, set = 0, binding = kCameraBinding) uniform CameraUniform { SpocBlock cam; };
#endif

#include "common/view_frame.glsl"
#include "common/pinhole_math.glsl"

// The stored depth: the reference pinhole's z.
real cam_depth(vec3 p) { return cam_to_view(p).z; }

// g(z), the depth ramp.
real spoc_ramp(real z) {
  return clamp((z - cam.ramp.x) / (cam.ramp.y - cam.ramp.x), real(0), real(1));
}
bool spoc_bump() { return cam.ramp.z > real(0.5); }

// f(r) and f'(r).
real spoc_falloff(real r) {
  real x = r / cam.pole.w;
  if (x >= real(1)) return real(0);
  return spoc_bump() ? real(4) * x * (real(1) - x) : real(1) - x;
}

real spoc_falloff_derivative(real r) {
  real x = r / cam.pole.w;
  if (x >= real(1)) return real(0);
  return spoc_bump() ? real(4) * (real(1) - real(2) * x) / cam.pole.w : real(-1) / cam.pole.w;
}

// The radial map r -> r' = r + D g(z) f(r) at depth z.
real spoc_distort(real r, real z) { return r + cam.pole.z * spoc_ramp(z) * spoc_falloff(r); }

bool cam_project(vec3 p, OUT(vec2) pixel, OUT(real) depth) {
  vec2 ppc;
  pixel = vec2(0);
  if (!ppc_project(p, ppc, depth)) return false;
  vec2 pole = vec2(cam.pole);
  vec2 q = ppc - pole;
  real r = length(q);
  real g = cam.pole.z * spoc_ramp(depth);
  if (!(r > real(0))) {
    // At the pole the radial direction is undefined: only an undisplaced pole has an image.
    pixel = pole;
    return g == real(0) || spoc_bump();
  }
  real rp = spoc_distort(r, depth);
  pixel = pole + q * (rp / r);
  // rp < 0: inward displacement through the pole; a pixel the division made infinite or NaN
  // has no image either.
  return rp >= real(0) && !any(isinf(pixel)) && !any(isnan(pixel));
}

// The inverse of spoc_distort at depth z; false where r' has no preimage (the linear profile's
// hole around the pole).
bool spoc_undistort(real rp, real z, OUT(real) r) {
  real g = cam.pole.z * spoc_ramp(z);  // the displacement at this depth, pixels
  real R = cam.pole.w;
  r = rp;
  if (g == real(0) || rp >= R) return true;
  if (!spoc_bump()) {
    r = (rp - g) / (real(1) - g / R);
    return r >= real(0);
  }
  // r' = r + G 4 (r/R)(1 - r/R): a quadratic in r; take the root continuous with r = r'.
  real b = real(1) + real(4) * g / R;
  real disc = b * b - real(16) * g * rp / (R * R);
  if (disc < real(0)) return false;
  r = real(2) * rp / (b + sqrt(disc));
  return true;
}

bool cam_unproject(vec2 pixel, real depth, OUT(vec3) p) {
  p = vec3(0);
  if (!cam_in_depth_range(depth)) return false;
  vec2 pole = vec2(cam.pole);
  vec2 q = pixel - pole;
  real rp = length(q);
  // The pole pixel itself has a preimage only where nothing is displaced radially there.
  if (rp == real(0) && cam.pole.z * spoc_ramp(depth) != real(0) && !spoc_bump()) return false;
  real r;
  if (!spoc_undistort(rp, depth, r)) return false;
  p = ppc_unproject(rp > real(0) ? pole + q * (r / rp) : pole, depth);
  return true;
}

// The image speed: the reference pinhole's image velocity and the depth's rate, carried through
// the radial map (its radial and tangential parts).
bool cam_ray_speed(vec3 p, vec3 dir, OUT(real) speed) {
  speed = real(0);
  vec2 ppc;
  real z;
  real len = length(dir);
  if (!ppc_project(p, ppc, z) || !(len > real(0)) || isinf(len)) return false;
  vec3 v = cam_to_view(p);
  vec3 dv = cam_direction_to_view(dir / len);
  vec2 dp = ppc_image_velocity(v, dv);
  real g = spoc_ramp(z);
  real dg = (z > cam.ramp.x && z < cam.ramp.y) ? real(1) / (cam.ramp.y - cam.ramp.x) : real(0);
  real D = cam.pole.z;
  vec2 q = ppc - vec2(cam.pole);
  real r = length(q);
  vec2 velocity;
  if (!(r > real(0))) {
    if (D * g != real(0) && !spoc_bump()) return false;
    velocity = (real(1) + D * g * spoc_falloff_derivative(real(0))) * dp;  // a scaling there
  } else {
    vec2 e = q / r;
    real dr = dot(e, dp);
    real rp = spoc_distort(r, z);
    if (rp < real(0)) return false;
    real drp = dr * (real(1) + D * g * spoc_falloff_derivative(r)) + D * spoc_falloff(r) * dg * dv.z;
    velocity = drp * e + rp * (dp - e * dr) / r;
  }
  speed = length(velocity);
  return !isinf(speed) && !isnan(speed);
}

// hierarchical walks this camera's rays stretch by stretch (common/stretch_walk.glsl).
#define CAM_STRETCH_BOUND 1
#include "common/stretch_depth_clip.glsl"
#include "common/stretch_margin.glsl"

// The displaced radius r' = r + D g f(r) over pinhole radii [r_lo, r_hi] and ramp values
// [g_lo, g_hi], clamped at 0 (below it nothing projects): r' increases with r at every g in
// [0, 1] (the fold-free bounds of cameras/spoc/spoc.h) and is affine in g, so its least value
// lies at r_lo and its greatest at r_hi, each at one end of the g interval.
vec2 spoc_radius_range(real r_lo, real r_hi, real g_lo, real g_hi) {
  real d = cam.pole.z, f_lo = spoc_falloff(r_lo), f_hi = spoc_falloff(r_hi);
  real lo = r_lo + min(d * g_lo * f_lo, d * g_hi * f_lo);
  real hi = r_hi + max(d * g_lo * f_hi, d * g_hi * f_hi);
  return vec2(max(lo, real(0)), max(hi, real(0)));
}

// The box of the sector around the pole with radii [rho.x, rho.y] over the directions from the
// pole to the reference image's segment [a, b]: less than a half-turn, swept from a to b, unless
// the segment passes (nearly) through the pole, where the whole disc is taken.
vec4 spoc_sector_box(vec2 a, vec2 b, vec2 rho) {
  vec2 pole = vec2(cam.pole);
  vec2 qa = a - pole, qb = b - pole;
  real la = length(qa), lb = length(qb);
  real turn = qa.x * qb.y - qa.y * qb.x;  // la lb sin(angle from qa to qb)
  vec4 disc = vec4(pole.x - rho.y, pole.y - rho.y, pole.x + rho.y, pole.y + rho.y);
  if (!(la > real(0)) || !(lb > real(0))) return disc;
  if (dot(qa, qb) <= real(0) && abs(turn) <= real(1e-3) * la * lb) return disc;
  vec2 ea = qa / la, eb = qb / lb;
  vec2 lo = min(min(rho.x * ea, rho.y * ea), min(rho.x * eb, rho.y * eb));
  vec2 hi = max(max(rho.x * ea, rho.y * ea), max(rho.x * eb, rho.y * eb));
  // The arc reaches rho.y along each axis direction it contains.
  real side = turn >= real(0) ? real(1) : real(-1);
  for (int k = 0; k < 4; ++k) {
    vec2 u = vec2(real(0));
    u[k % 2] = k < 2 ? real(1) : real(-1);
    if (side * (ea.x * u.y - ea.y * u.x) >= real(0) && side * (u.x * eb.y - u.y * eb.x) >= real(0)) {
      lo = min(lo, rho.y * u);
      hi = max(hi, rho.y * u);
    }
  }
  return vec4(pole.x + lo.x, pole.y + lo.y, pole.x + hi.x, pole.y + hi.y);
}

// The reference pinhole's pixel of a view-space point in front of the eye (no range test).
vec2 spoc_reference_pixel(vec3 v) {
  return vec2(cam.intrinsics) * (vec2(v) / v.z) + vec2(cam.intrinsics.z, cam.intrinsics.w);
}

// A conservative bound over the stretch t in [t0, t1] of origin + t dir: every point of it that
// projects has its pixel in box (xy least, zw greatest) and its depth in depth; false when none
// projects. The depth, the reference pinhole's z, is affine in t, so the stretch is clipped to
// [near, far] exactly (common/stretch_depth_clip.glsl) and the depths span its ends'. The reference pinhole images the clipped
// stretch to the segment [a, b]; the radial map keeps each point's direction from the pole and
// moves its radius r, within [distance from the pole to [a, b], the farther end's], to r' within
// spoc_radius_range at the ramp values of the depth interval (g is monotone in z). The image so
// lies in the sector spoc_sector_box bounds, which the shared margins widen past float rounding
// (common/stretch_margin.glsl).
bool cam_stretch_bound(vec3 origin, vec3 dir, real t0, real t1, OUT(vec4) box, OUT(vec2) depth) {
  box = vec4(real(0));
  depth = vec2(real(0));
  vec3 va, vb;
  if (!stretch_clip_to_depth_range(origin, dir, t0, t1, va, vb)) return false;
  real z_lo = max(cam.eye_near.w, min(va.z, vb.z)), z_hi = min(cam.right_far.w, max(va.z, vb.z));
  depth = stretch_depth_with_margin(z_lo, z_hi);
  box = stretch_unbounded_box();
  if (!(min(va.z, vb.z) > real(0))) return true;
  vec2 a = spoc_reference_pixel(va), b = spoc_reference_pixel(vb);
  vec2 pole = vec2(cam.pole), ab = b - a;
  real len2 = dot(ab, ab);
  real s = len2 > real(0) ? clamp(dot(pole - a, ab) / len2, real(0), real(1)) : real(0);
  real r_lo = length(a + s * ab - pole), r_hi = max(length(a - pole), length(b - pole));
  vec2 rho = spoc_radius_range(r_lo, r_hi, spoc_ramp(depth.x), spoc_ramp(depth.y));
  box = stretch_box_with_margin(spoc_sector_box(a, b, rho));
  return true;
}

#ifndef __cplusplus
// Per-vertex projection; the capture subdivides triangles beforehand so that linear
// rasterization between projected vertices stays within the stated error.
#include "common/subdivided_clip.glsl"
#endif

#endif
