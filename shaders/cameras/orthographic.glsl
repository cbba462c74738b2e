// Orthographic camera (cameras/orthographic/orthographic.h), in the dialect of device_dialect.h:
// its kernels compile this text and the C++ camera includes it, so its math is written once.
// What only the kernels run (the block binding, the clip position) sits outside __cplusplus.
#ifndef OCCAM_CAMERA_GLSL
#define OCCAM_CAMERA_GLSL

#ifndef __cplusplus
#include "device_interface.h"
#include "device_dialect.h"

layout(std140, set = 0, binding = kCameraBinding) uniform CameraUniform { OrthographicBlock cam; };

// One projective piece whose w is 1 (common/single_piece.glsl takes the depth for w).
#define CAM_PIECE_MAP 1
#endif

#include "common/view_frame.glsl"

// The stored depth: distance from the image plane along the view axis.
real cam_depth(vec3 p) { return cam_to_view(p).z; }

bool cam_project(vec3 p, OUT(vec2) pixel, OUT(real) depth) {
  vec3 v = cam_to_view(p);
  depth = v.z;
  pixel = vec2(v) * cam.scale.x + real(0.5) * vec2(cam.scale.y, cam.scale.z);
  return cam_in_depth_range(v.z) && !any(isinf(pixel)) && !any(isnan(pixel));
}

bool cam_unproject(vec2 pixel, real depth, OUT(vec3) p) {
  vec2 xy = (pixel - real(0.5) * vec2(cam.scale.y, cam.scale.z)) / cam.scale.x;
  p = vec3(cam.eye_near) + xy.x * vec3(cam.right_far) + xy.y * vec3(cam.down) +
      depth * vec3(cam.forward);
  return cam_in_depth_range(depth);
}

bool cam_ray_speed(vec3 p, vec3 dir, OUT(real) speed) {
  real len = length(dir);
  speed = real(0);
  if (!cam_in_depth_range(cam_to_view(p).z) || !(len > real(0)) || isinf(len)) return false;
  speed = cam.scale.x * length(vec2(cam_direction_to_view(dir / len)));
  return !isinf(speed) && !isnan(speed);
}

// The projection is affine, so a world line's image is a line along which t and the depth are
// affine: a projective map with w = 1, over which dda and the line walk run as on the pinhole.
bool cam_project_in_piece(vec3 p, int /*piece*/, OUT(vec2) pixel, OUT(real) w, OUT(real) depth) {
  w = real(1);
  return cam_project(p, pixel, depth);
}

bool cam_depth_affine_in_w(int /*piece*/) { return true; }

#ifndef __cplusplus
vec4 cam_clip_position(vec3 p) {
  vec3 v = cam_to_view(p);
  vec2 ndc = 2.0 * v.xy * cam.scale.x / cam.scale.yz;
  float n = cam.eye_near.w, f = cam.right_far.w;
  return vec4(ndc, (f - v.z) / (f - n), 1.0);  // reverse-Z like the pinhole: 1 at near
}
#endif

#endif
