// The view frame of a camera block (device_interface.h) that begins with eye_near, right_far,
// down and forward, in the dialect of device_dialect.h: the kernels include it after declaring
// the block `cam`, and the C++ cameras inside their math class (PinholeMath in
// cameras/pinhole/pinhole_math.h, and the math class in each camera's header).
vec3 cam_direction_to_view(vec3 d) {
  return vec3(dot(d, vec3(cam.right_far)), dot(d, vec3(cam.down)), dot(d, vec3(cam.forward)));
}

vec3 cam_to_view(vec3 p) { return cam_direction_to_view(p - vec3(cam.eye_near)); }

// Near <= z <= far; false for NaN.
bool cam_in_depth_range(real z) { return z >= cam.eye_near.w && z <= cam.right_far.w; }
