// Helpers for cameras whose block (device_interface.h) begins with eye_near, right_far, down and forward (the
// GPU side of cameras/view_frame.h). Include after declaring the block.
vec3 cam_direction_to_view(vec3 d) { return vec3(dot(d, cam.right_far.xyz), dot(d, cam.down.xyz), dot(d, cam.forward.xyz)); }

vec3 cam_to_view(vec3 p) { return cam_direction_to_view(p - cam.eye_near.xyz); }

bool cam_in_depth_range(float z) { return z >= cam.eye_near.w && z <= cam.right_far.w; }

