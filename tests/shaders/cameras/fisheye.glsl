// Equidistant fisheye (test only; the model is in tests/cameras/fisheye.h), in the dialect of
// shaders/device_dialect.h: its kernels compile this text and the C++ camera includes it, so the
// whole camera is that header, this file and the line that hands it to the suites. The block is
// declared here too: the kernels read it as their uniform, the C++ camera fills it in its own
// precision and packs it in float.
#ifndef OCCAM_CAMERA_GLSL
#define OCCAM_CAMERA_GLSL

#ifndef __cplusplus
#include "device_interface.h"
#include "device_dialect.h"
#endif

// The block's one member list (OCCAM_BLOCK, device_interface.h): the struct on both sides, and
// its layout for tests/layout.
#define FISHEYE_MEMBERS(M, A)                                                  \
  M(vec4, eye_near)  /* xyz eye, w near */                                     \
  M(vec4, right_far) /* xyz right axis, w far */                               \
  M(vec4, down)      /* xyz image-down axis */                                 \
  M(vec4, forward)   /* xyz optical axis */                                    \
  M(vec4, lens)      /* pixels per radian, largest angle off the axis, centre */ \
  M(vec4, image)     /* width, height */
OCCAM_BLOCK(FisheyeBlock, FISHEYE_MEMBERS);

#ifdef __cplusplus
FisheyeBlock cam;
#else
layout(std140, set = 0, binding = kCameraBinding) uniform CameraUniform { FisheyeBlock cam; };
#endif

#include "common/view_frame.glsl"

vec2 fisheye_centre() { return vec2(cam.lens.z, cam.lens.w); }

// The stored depth: distance from the eye.
real cam_depth(vec3 p) { return length(p - vec3(cam.eye_near)); }

bool cam_project(vec3 p, OUT(vec2) pixel, OUT(real) depth) {
  vec3 v = cam_to_view(p);
  depth = length(v);
  real rho = length(vec2(v));
  real angle = atan(rho, v.z);
  // angle / rho tends to 1 / z on the axis.
  real scale = rho > real(0) ? cam.lens.x * angle / rho : cam.lens.x / v.z;
  pixel = fisheye_centre() + scale * vec2(v);
  return cam_in_depth_range(depth) && angle <= cam.lens.y && !any(isinf(pixel)) &&
         !any(isnan(pixel));
}

// The unit world direction of the pixel's ray; false outside the image circle.
bool fisheye_direction(vec2 pixel, OUT(vec3) d) {
  vec2 q = pixel - fisheye_centre();
  real r = length(q);
  real angle = r / cam.lens.x;
  vec2 side = r > real(0) ? q * (sin(angle) / r) : vec2(0);
  d = side.x * vec3(cam.right_far) + side.y * vec3(cam.down) + cos(angle) * vec3(cam.forward);
  return angle <= cam.lens.y;
}

bool cam_unproject(vec2 pixel, real depth, OUT(vec3) p) {
  vec3 d;
  bool in_circle = fisheye_direction(pixel, d);
  p = vec3(cam.eye_near) + depth * d;
  return cam_in_depth_range(depth) && in_circle && !any(isinf(p)) && !any(isnan(p));
}

// pixel = c + f angle e, e = (x, y) / rho: differentiate angle = atan(rho, z) and e.
bool cam_ray_speed(vec3 p, vec3 dir, OUT(real) speed) {
  vec2 pixel;
  real depth;
  real len = length(dir);
  speed = real(0);
  if (!cam_project(p, pixel, depth) || !(len > real(0)) || isinf(len)) return false;
  vec3 v = cam_to_view(p);
  vec3 d = cam_direction_to_view(dir / len);
  real rho = length(vec2(v));
  vec2 velocity;
  if (rho > real(0)) {
    vec2 e = vec2(v) / rho;
    real drho = dot(e, vec2(d));
    real dangle = (v.z * drho - rho * d.z) / (rho * rho + v.z * v.z);
    velocity = cam.lens.x * (dangle * e + atan(rho, v.z) * (vec2(d) - e * drho) / rho);
  } else {
    velocity = cam.lens.x * vec2(d) / v.z;  // on the axis the map is the pinhole's
  }
  speed = length(velocity);
  return !isinf(speed) && !isnan(speed);
}

#ifndef __cplusplus
#include "common/subdivided_clip.glsl"
#endif

#endif
