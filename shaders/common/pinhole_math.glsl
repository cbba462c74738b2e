// The planar pinhole's projection over a camera block that begins with OCCAM_PINHOLE_MEMBERS
// (device_interface.h): shared by the pinhole and by cameras built on a reference pinhole.
// Include after the block and common/view_frame.glsl.
bool ppc_project(vec3 p, out vec2 pixel, out float depth) {
  vec3 v = cam_to_view(p);
  depth = v.z;
  pixel = vec2(0.0);
  if (!cam_in_depth_range(v.z)) return false;
  pixel = cam.intrinsics.xy * (v.xy / v.z) + cam.intrinsics.zw;
  return !any(isinf(pixel)) && !any(isnan(pixel));
}

vec3 ppc_unproject(vec2 pixel, float depth) {
  vec2 xy = (pixel - cam.intrinsics.zw) / cam.intrinsics.xy;
  return cam.eye_near.xyz + depth * (xy.x * cam.right_far.xyz + xy.y * cam.down.xyz + cam.forward.xyz);
}

// Image velocity of a point moving with unit direction d (view space), quotient rule.
vec2 ppc_image_velocity(vec3 v, vec3 d) { return cam.intrinsics.xy * (d.xy * v.z - v.xy * d.z) / (v.z * v.z); }
