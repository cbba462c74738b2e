// Planar pinhole camera (cameras/pinhole/pinhole.h): its math is common/pinhole_math.glsl, in the
// dialect of device_dialect.h, so the C++ camera includes this text too (PinholeCameraMath). What
// only the kernels run sits outside __cplusplus. Depth is view-space z.
#ifndef OCCAM_CAMERA_GLSL
#define OCCAM_CAMERA_GLSL

#ifndef __cplusplus
#include "device_interface.h"
#include "device_dialect.h"

layout(std140, set = 0, binding = kCameraBinding) uniform CameraUniform { PinholeBlock cam; };
#endif

#include "common/view_frame.glsl"
#include "common/pinhole_math.glsl"

// The stored depth: view-space z.
real cam_depth(vec3 p) { return cam_to_view(p).z; }

bool cam_project(vec3 p, OUT(vec2) pixel, OUT(real) depth) { return ppc_project(p, pixel, depth); }

bool cam_unproject(vec2 pixel, real depth, OUT(vec3) p) {
  p = ppc_unproject(pixel, depth);
  return cam_in_depth_range(depth);
}

bool cam_ray_speed(vec3 p, vec3 dir, OUT(real) speed) { return ppc_ray_speed(p, dir, speed); }

#ifndef __cplusplus
// Linear in p (not via the pixel), so the fixed-function clipper handles triangles that cross
// the near plane.
vec4 cam_clip_position(vec3 p) {
  vec3 v = cam_to_view(p);
  vec2 ndc_times_z = (2.0 * (cam.intrinsics.xy * v.xy + cam.intrinsics.zw * v.z) / cam.image.xy) - v.z;
  float n = cam.eye_near.w, f = cam.right_far.w;
  return vec4(ndc_times_z, n * (f - v.z) / (f - n), v.z);
}
#endif

#endif
