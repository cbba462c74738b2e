// Orthographic camera: GPU twin of cameras/orthographic/orthographic.cpp.
#ifndef OCCAM_CAMERA_GLSL
#define OCCAM_CAMERA_GLSL

#include "device_interface.h"
#include "device_dialect.h"

layout(std140, set = 0, binding = kCameraBinding) uniform CameraUniform { OrthographicBlock cam; };

#include "common/view_frame.glsl"

// The stored depth: distance from the image plane along the view axis.
float cam_depth(vec3 p) { return cam_to_view(p).z; }

bool cam_project(vec3 p, out vec2 pixel, out float depth) {
  vec3 v = cam_to_view(p);
  depth = v.z;
  pixel = v.xy * cam.scale.x + 0.5 * cam.scale.yz;
  return cam_in_depth_range(v.z);
}

bool cam_unproject(vec2 pixel, float depth, out vec3 p) {
  vec2 xy = (pixel - 0.5 * cam.scale.yz) / cam.scale.x;
  p = cam.eye_near.xyz + xy.x * cam.right_far.xyz + xy.y * cam.down.xyz + depth * cam.forward.xyz;
  return cam_in_depth_range(depth);
}

bool cam_ray_speed(vec3 p, vec3 dir, out float speed) {
  float len = length(dir);
  speed = 0.0;
  if (!cam_in_depth_range(cam_to_view(p).z) || !(len > 0.0)) return false;
  vec2 d = cam_direction_to_view(dir).xy / len;
  speed = cam.scale.x * length(d);
  return true;
}

vec4 cam_clip_position(vec3 p) {
  vec3 v = cam_to_view(p);
  vec2 ndc = 2.0 * v.xy * cam.scale.x / cam.scale.yz;
  float n = cam.eye_near.w, f = cam.right_far.w;
  return vec4(ndc, (f - v.z) / (f - n), 1.0);  // reverse-Z like the pinhole: 1 at near
}

#endif
