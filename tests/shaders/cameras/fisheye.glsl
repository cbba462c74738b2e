// Equidistant fisheye (test only): GPU twin of tests/cameras/fisheye.cpp.
#ifndef OCCAM_CAMERA_GLSL
#define OCCAM_CAMERA_GLSL

#include "cameras/fisheye_block.h"
#include "device_dialect.h"

layout(std140, set = 0, binding = kCameraBinding) uniform CameraUniform { FisheyeBlock cam; };

#include "common/view_frame.glsl"

// The stored depth: distance from the eye.
float cam_depth(vec3 p) { return length(p - cam.eye_near.xyz); }

bool cam_project(vec3 p, out vec2 pixel, out float depth) {
  vec3 v = cam_to_view(p);
  depth = length(v);
  float rho = length(v.xy);
  float angle = atan(rho, v.z);
  float scale = rho > 0.0 ? cam.lens.x * angle / rho : cam.lens.x / v.z;
  pixel = cam.lens.zw + scale * v.xy;
  return cam_in_depth_range(depth) && angle <= cam.lens.y;
}

bool cam_unproject(vec2 pixel, float depth, out vec3 p) {
  vec2 q = pixel - cam.lens.zw;
  float r = length(q);
  float angle = r / cam.lens.x;
  vec2 side = r > 0.0 ? q * (sin(angle) / r) : vec2(0.0);
  vec3 d = side.x * cam.right_far.xyz + side.y * cam.down.xyz + cos(angle) * cam.forward.xyz;
  p = cam.eye_near.xyz + depth * d;
  return cam_in_depth_range(depth) && angle <= cam.lens.y;
}

bool cam_ray_speed(vec3 p, vec3 dir, out float speed) {
  vec2 pixel;
  float depth;
  float len = length(dir);
  speed = 0.0;
  if (!cam_project(p, pixel, depth) || !(len > 0.0)) return false;
  vec3 v = cam_to_view(p);
  vec3 d = cam_direction_to_view(dir / len);
  float rho = length(v.xy);
  vec2 velocity;
  if (rho > 0.0) {
    vec2 e = v.xy / rho;
    float drho = dot(e, d.xy);
    float dangle = (v.z * drho - rho * d.z) / (rho * rho + v.z * v.z);
    velocity = cam.lens.x * (dangle * e + atan(rho, v.z) * (d.xy - e * drho) / rho);
  } else {
    velocity = cam.lens.x * d.xy / v.z;
  }
  speed = length(velocity);
  return true;
}

#include "common/subdivided_clip.glsl"

#endif
