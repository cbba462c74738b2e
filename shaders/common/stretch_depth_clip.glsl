// The stretch t in [t0, t1] of origin + t dir clipped to the depth range, for a camera whose
// depth is view-space z (common/view_frame.glsl): z is affine in t, so the clip is exact. The
// first step of a stretch bound (cam_stretch_bound) on such a camera, shared so that each bound
// starts from the same clipped ends. In the dialect of device_dialect.h; no include guard, since
// each camera's C++ math class includes its own copy.

// The clipped stretch's ends in view space; false when no point of it is in the depth range.
bool stretch_clip_to_depth_range(vec3 origin, vec3 dir, real t0, real t1, OUT(vec3) va,
                                 OUT(vec3) vb) {
  real z_origin = cam_to_view(origin).z, z_rate = dot(dir, vec3(cam.forward));
  real near = cam.eye_near.w, far = cam.right_far.w;
  va = vec3(real(0));
  vb = vec3(real(0));
  if (z_rate != real(0)) {
    real ta = (near - z_origin) / z_rate, tb = (far - z_origin) / z_rate;
    t0 = max(t0, min(ta, tb));
    t1 = min(t1, max(ta, tb));
  } else if (!cam_in_depth_range(z_origin)) {
    return false;
  }
  if (!(t1 >= t0)) return false;
  va = cam_to_view(origin + t0 * dir);
  vb = cam_to_view(origin + t1 * dir);
  return true;
}
