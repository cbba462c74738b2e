// The planar pinhole's projection over a camera block that begins with OCCAM_PINHOLE_MEMBERS
// (device_interface.h), in the dialect of device_dialect.h: the pinhole's kernels, the kernels of
// cameras built on a reference pinhole, and the C++ pinhole (cameras/pinhole/pinhole_math.h) all
// run this text. Include after view_frame.glsl.

// Depth is view-space z; points outside [near, far] (behind the eye, w near 0) have no pixel.
bool ppc_project(vec3 p, OUT(vec2) pixel, OUT(real) depth) {
  vec3 v = cam_to_view(p);
  depth = v.z;
  pixel = vec2(0);
  if (!cam_in_depth_range(v.z)) return false;
  pixel = vec2(cam.intrinsics) * (vec2(v) / v.z) + vec2(cam.intrinsics.z, cam.intrinsics.w);
  return !any(isinf(pixel)) && !any(isnan(pixel));
}

// World direction of the pixel's ray, scaled to advance one unit of z.
vec3 ppc_per_depth(vec2 pixel) {
  vec2 xy = (pixel - vec2(cam.intrinsics.z, cam.intrinsics.w)) / vec2(cam.intrinsics);
  return xy.x * vec3(cam.right_far) + xy.y * vec3(cam.down) + vec3(cam.forward);
}

vec3 ppc_unproject(vec2 pixel, real depth) { return vec3(cam.eye_near) + depth * ppc_per_depth(pixel); }

// Image velocity of a point moving with unit direction d (view space), quotient rule.
vec2 ppc_image_velocity(vec3 v, vec3 d) {
  return vec2(cam.intrinsics) * (vec2(d) * v.z - vec2(v) * d.z) / (v.z * v.z);
}

// Pixels per unit of t of the point p moving along dir, analytic.
bool ppc_ray_speed(vec3 p, vec3 dir, OUT(real) speed) {
  vec3 v = cam_to_view(p);
  real len = length(dir);
  speed = real(0);
  if (!cam_in_depth_range(v.z) || !(len > real(0)) || isinf(len)) return false;
  speed = length(ppc_image_velocity(v, cam_direction_to_view(dir / len)));
  return !isinf(speed) && !isnan(speed);
}
