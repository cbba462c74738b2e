// The pinhole's CameraBlock members (Camera::pack_std140 of cameras/pinhole), included at the top
// of the blocks of the pinhole and of cameras built on one, so the layout has one text.
  vec4 eye_near;    // xyz eye, w near
  vec4 right_far;   // xyz right axis, w far
  vec4 down;        // xyz image-down axis
  vec4 forward;     // xyz optical axis
  vec4 intrinsics;  // fx, fy, cx, cy in pixels
  vec4 image;       // width, height
