// Planar pinhole camera: GPU twin of cameras/pinhole/pinhole.cpp. Depth is view-space z.
#ifndef OCCAM_CAMERA_GLSL
#define OCCAM_CAMERA_GLSL

layout(std140, set = 0, binding = 0) uniform CameraBlock {
  vec4 eye_near;    // xyz eye, w near
  vec4 right_far;   // xyz right axis, w far
  vec4 down;        // xyz image-down axis
  vec4 forward;     // xyz optical axis
  vec4 intrinsics;  // fx, fy, cx, cy in pixels
  vec4 image;       // width, height
} cam;

#include "common/view_frame.glsl"

bool cam_project(vec3 p, out vec2 pixel, out float depth) {
  vec3 v = cam_to_view(p);
  depth = v.z;
  pixel = vec2(0.0);
  if (!cam_in_depth_range(v.z)) return false;
  pixel = cam.intrinsics.xy * (v.xy / v.z) + cam.intrinsics.zw;
  return !any(isinf(pixel)) && !any(isnan(pixel));
}

bool cam_unproject(vec2 pixel, float depth, out vec3 p) {
  vec2 xy = (pixel - cam.intrinsics.zw) / cam.intrinsics.xy;
  p = cam.eye_near.xyz + depth * (xy.x * cam.right_far.xyz + xy.y * cam.down.xyz + cam.forward.xyz);
  return cam_in_depth_range(depth);
}

bool cam_ray_speed(vec3 p, vec3 dir, out float speed) {
  vec3 v = cam_to_view(p);
  speed = 0.0;
  float len = length(dir);
  if (!cam_in_depth_range(v.z) || !(len > 0.0)) return false;
  vec3 d = cam_direction_to_view(dir) / len;
  vec2 duv = cam.intrinsics.xy * (d.xy * v.z - v.xy * d.z) / (v.z * v.z);
  speed = length(duv);
  return true;
}

// Homogeneous clip position for raster capture. Linear in p, so the fixed-function clipper
// handles triangles that cross the near plane. Reverse-Z depth: 1 at near, 0 at far.
vec4 cam_clip_position(vec3 p) {
  vec3 v = cam_to_view(p);
  vec2 ndc_times_z = (2.0 * (cam.intrinsics.xy * v.xy + cam.intrinsics.zw * v.z) / cam.image.xy) - v.z;
  float n = cam.eye_near.w, f = cam.right_far.w;
  return vec4(ndc_times_z, n * (f - v.z) / (f - n), v.z);
}

#endif
