#version 450
// Runs the camera's GLSL functions over a batch of cases so tests can hold them to the C++
// reference (one thread per case).
#extension GL_GOOGLE_include_directive : require
#include "camera.glsl"
#include "camera_case.h"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = kContractCases) readonly buffer Cases { CameraCase cases[]; };
layout(std430, set = 0, binding = kContractAnswers) writeonly buffer Answers { CameraAnswer answers[]; };
layout(push_constant) uniform Push { uint count; } push;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= push.count) return;
  CameraCase c = cases[i];
  CameraAnswer a;
  vec2 pixel;
  float depth;
  bool ok = cam_project(c.world.xyz, pixel, depth);
  a.projected = ok ? vec4(pixel, depth, 1.0) : vec4(0.0);
  vec3 p;
  ok = cam_unproject(c.pixel_depth.xy, c.pixel_depth.z, p);
  a.unprojected = ok ? vec4(p, 1.0) : vec4(0.0);
  float speed;
  ok = cam_ray_speed(c.world.xyz, c.direction.xyz, speed);
  a.speed = ok ? vec4(speed, 0.0, 0.0, 1.0) : vec4(0.0);
  answers[i] = a;
}
