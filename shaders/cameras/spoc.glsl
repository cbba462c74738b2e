// Single-pole occlusion camera: GPU twin of cameras/spoc/spoc.cpp (see its doc block).
#ifndef OCCAM_CAMERA_GLSL
#define OCCAM_CAMERA_GLSL

#include "device_interface.h"
#include "device_dialect.h"

layout(std140, set = 0, binding = kCameraBinding) uniform CameraUniform { SpocBlock cam; };

#include "common/view_frame.glsl"
#include "common/pinhole_math.glsl"

// The stored depth: the reference pinhole's z.
float cam_depth(vec3 p) { return cam_to_view(p).z; }

float spoc_ramp(float z) { return clamp((z - cam.ramp.x) / (cam.ramp.y - cam.ramp.x), 0.0, 1.0); }
bool spoc_bump() { return cam.ramp.z > 0.5; }

float spoc_falloff(float r) {
  float x = r / cam.pole.w;
  if (x >= 1.0) return 0.0;
  return spoc_bump() ? 4.0 * x * (1.0 - x) : 1.0 - x;
}

float spoc_falloff_derivative(float r) {
  float x = r / cam.pole.w;
  if (x >= 1.0) return 0.0;
  return spoc_bump() ? 4.0 * (1.0 - 2.0 * x) / cam.pole.w : -1.0 / cam.pole.w;
}

bool cam_project(vec3 p, out vec2 pixel, out float depth) {
  vec2 ppc;
  pixel = vec2(0.0);
  if (!ppc_project(p, ppc, depth)) return false;
  vec2 q = ppc - cam.pole.xy;
  float r = length(q);
  float g = cam.pole.z * spoc_ramp(depth);
  if (!(r > 0.0)) {
    pixel = cam.pole.xy;
    return g == 0.0 || spoc_bump();
  }
  float rp = r + g * spoc_falloff(r);
  pixel = cam.pole.xy + q * (rp / r);
  // As SpocCamera::project: a pixel the division made infinite or NaN has no image.
  return rp >= 0.0 && !any(isinf(pixel)) && !any(isnan(pixel));
}

bool spoc_undistort(float rp, float z, out float r) {
  float g = cam.pole.z * spoc_ramp(z);
  float R = cam.pole.w;
  r = rp;
  if (g == 0.0 || rp >= R) return true;
  if (!spoc_bump()) {
    r = (rp - g) / (1.0 - g / R);
    return r >= 0.0;
  }
  float b = 1.0 + 4.0 * g / R;
  float disc = b * b - 16.0 * g * rp / (R * R);
  if (disc < 0.0) return false;
  r = 2.0 * rp / (b + sqrt(disc));
  return true;
}

bool cam_unproject(vec2 pixel, float depth, out vec3 p) {
  p = vec3(0.0);
  if (!cam_in_depth_range(depth)) return false;
  vec2 q = pixel - cam.pole.xy;
  float rp = length(q);
  if (rp == 0.0 && cam.pole.z * spoc_ramp(depth) != 0.0 && !spoc_bump()) return false;
  float r;
  if (!spoc_undistort(rp, depth, r)) return false;
  p = ppc_unproject(rp > 0.0 ? cam.pole.xy + q * (r / rp) : cam.pole.xy, depth);
  return true;
}

bool cam_ray_speed(vec3 p, vec3 dir, out float speed) {
  speed = 0.0;
  vec2 ppc;
  float z;
  float len = length(dir);
  if (!ppc_project(p, ppc, z) || !(len > 0.0)) return false;
  vec3 v = cam_to_view(p);
  vec3 dv = cam_direction_to_view(dir) / len;
  vec2 dp = ppc_image_velocity(v, dv);
  float g = spoc_ramp(z);
  float dg = (z > cam.ramp.x && z < cam.ramp.y) ? 1.0 / (cam.ramp.y - cam.ramp.x) : 0.0;
  float D = cam.pole.z;
  vec2 q = ppc - cam.pole.xy;
  float r = length(q);
  vec2 velocity;
  if (!(r > 0.0)) {
    if (D * g != 0.0 && !spoc_bump()) return false;
    velocity = (1.0 + D * g * spoc_falloff_derivative(0.0)) * dp;
  } else {
    vec2 e = q / r;
    float dr = dot(e, dp);
    float rp = r + D * g * spoc_falloff(r);
    if (rp < 0.0) return false;
    float drp = dr * (1.0 + D * g * spoc_falloff_derivative(r)) + D * spoc_falloff(r) * dg * dv.z;
    velocity = drp * e + rp * (dp - e * dr) / r;
  }
  speed = length(velocity);
  return true;
}

// Per-vertex projection; the capture subdivides triangles beforehand so that linear
// rasterization between projected vertices stays within the stated error.
#include "common/subdivided_clip.glsl"

#endif
