// Planar pinhole camera (cameras/pinhole/pinhole.h): its math is common/pinhole_math.glsl, which
// the C++ camera runs too. Depth is view-space z.
#ifndef OCCAM_CAMERA_GLSL
#define OCCAM_CAMERA_GLSL

#include "device_interface.h"
#include "device_dialect.h"

layout(std140, set = 0, binding = kCameraBinding) uniform CameraUniform { PinholeBlock cam; };

#include "common/view_frame.glsl"
#include "common/pinhole_math.glsl"

// The stored depth: view-space z.
float cam_depth(vec3 p) { return cam_to_view(p).z; }

bool cam_project(vec3 p, out vec2 pixel, out float depth) { return ppc_project(p, pixel, depth); }

bool cam_unproject(vec2 pixel, float depth, out vec3 p) {
  p = ppc_unproject(pixel, depth);
  return cam_in_depth_range(depth);
}

bool cam_ray_speed(vec3 p, vec3 dir, out float speed) { return ppc_ray_speed(p, dir, speed); }

// Linear in p (not via the pixel), so the fixed-function clipper handles triangles that cross
// the near plane.
vec4 cam_clip_position(vec3 p) {
  vec3 v = cam_to_view(p);
  vec2 ndc_times_z = (2.0 * (cam.intrinsics.xy * v.xy + cam.intrinsics.zw * v.z) / cam.image.xy) - v.z;
  float n = cam.eye_near.w, f = cam.right_far.w;
  return vec4(ndc_times_z, n * (f - v.z) / (f - n), v.z);
}

#endif
