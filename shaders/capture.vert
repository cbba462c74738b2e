#version 450
// Raster capture, vertex stage: the camera's own projection places each vertex.
#extension GL_GOOGLE_include_directive : require
#include "camera.glsl"

layout(location = 0) in vec3 position;
layout(location = 0) out float v_depth;

void main() {
  v_depth = cam_depth(position);
  gl_Position = cam_clip_position(position);
}
