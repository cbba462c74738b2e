#version 450
// Raster capture, fragment stage: writes one impostor texel. The depth is the camera's at the
// interpolated world point (perspective-correct, so on the triangle): exact where lines image to
// lines, and for subdivided cameras the depth of a surface point that images within the
// subdivision's bound of the texel, whatever the camera's depth is (view z, distance, ...). The
// rest comes from per-triangle buffers.
#extension GL_GOOGLE_include_directive : require
#include "camera.glsl"
#include "common/shading.glsl"

layout(std430, set = 0, binding = kCaptureNormals) readonly buffer FaceNormals { vec4 face_normals[]; };
layout(std430, set = 0, binding = kCaptureObjects) readonly buffer FaceObjects { uint face_objects[]; };
layout(std430, set = 0, binding = kCaptureAlbedo) readonly buffer ObjectAlbedo { vec4 object_albedo[]; };
// The scene triangle each drawn triangle came from (drawn meshes may be subdivided).
layout(std430, set = 0, binding = kCaptureParents) readonly buffer FaceParents { uint face_parent[]; };

// The previous layer's depths when peeling (CapturePush::peel_width > 0); 0 where it is empty.
layout(std430, set = 0, binding = kCapturePeel) readonly buffer PeelDepth { float peel_depth[]; };

layout(push_constant) uniform PushBlock { CapturePush push; };

layout(location = 1) in vec3 v_world;
#ifdef CAM_CAPTURE_PIECES
layout(location = 2) flat in int v_piece;
#endif
layout(location = 0) out float out_depth;
layout(location = 1) out vec4 out_colour;
layout(location = 2) out vec4 out_normal;
layout(location = 3) out uvec2 out_id;  // object + 1 (0 = empty), triangle within the scene

void main() {
  uint triangle = push.first_triangle + uint(gl_PrimitiveID);
  vec3 n = face_normals[triangle].xyz;
  uint object = face_objects[triangle];
#ifndef CAM_CAPTURE_PIECES
  out_depth = cam_depth(v_world);
#else
  if (!cam_piece_depth(v_world, v_piece, out_depth)) discard;
  // Reverse-Z as the other cameras' clip positions give it, so depth tests order all pieces.
  float near = cam.eye_near.w, far = cam.right_far.w;
  gl_FragDepth = near * (far - out_depth) / ((far - near) * out_depth);
#endif
  if (push.peel_width > 0u) {
    // Depth peeling: keep only what lies behind the previous layer; nothing where it is empty.
    float before = peel_depth[uint(gl_FragCoord.y) * push.peel_width + uint(gl_FragCoord.x)];
    if (before <= 0.0 || out_depth <= before * (1.0 + kPeelRelativeGap)) discard;
  }
  out_colour = vec4(shade(object_albedo[object].rgb, n), 1.0);
  out_normal = vec4(n, 0.0);
  out_id = uvec2(object + 1u, face_parent[triangle]);
}
