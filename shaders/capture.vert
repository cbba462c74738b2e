#version 450
// Raster capture, vertex stage: the camera's own projection places each vertex, and the world
// point travels to the fragment stage, which asks the camera for its depth. Cameras made of
// several projective pieces (CAM_CAPTURE_PIECES) draw one instance per piece, clipped by its
// planes.
#extension GL_GOOGLE_include_directive : require
#include "camera.glsl"

layout(location = 0) in vec3 position;
layout(location = 1) out vec3 v_world;

#ifdef CAM_CAPTURE_PIECES
layout(location = 2) flat out int v_piece;
out gl_PerVertex {
  vec4 gl_Position;
  float gl_ClipDistance[kGraphMaxClips];
};

void main() {
  v_piece = gl_InstanceIndex;
  v_world = position;
  gl_Position = cam_piece_clip_position(position, v_piece);
  for (int k = 0; k < kGraphMaxClips; ++k)
    gl_ClipDistance[k] = cam_piece_clip_distance(position, v_piece, k);
}
#else
void main() {
  v_world = position;
  gl_Position = cam_clip_position(position);
}
#endif
