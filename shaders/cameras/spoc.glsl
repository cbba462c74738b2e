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

#ifndef __cplusplus
// Per-vertex projection; the capture subdivides triangles beforehand so that linear
// rasterization between projected vertices stays within the stated error.
#include "common/subdivided_clip.glsl"
#endif

#endif
