// The margins a camera's stretch bound (cam_stretch_bound) widens its computed box and depth
// interval by, past the float rounding that separates them from a probe's projection: every
// camera with a stretch bound includes this text and passes its bound through it, so one pair of
// margins (kStretchMarginPx, kStretchMarginRelative in device_interface.h) holds for all, and
// CameraContract.StretchBoundContainsTheRay holds in float too. In the dialect of
// device_dialect.h; no include guard, since each camera's C++ math class includes its own copy.
// The box that bounds nothing: the whole plane, finite in float.
vec4 stretch_unbounded_box() {
  real unbounded = real(3.0e38);
  return vec4(-unbounded, -unbounded, unbounded, unbounded);
}

// Depths [lo, hi] widened by the relative margin of the farther end.
vec2 stretch_depth_with_margin(real lo, real hi) {
  real margin = kStretchMarginRelative * hi;
  return vec2(lo - margin, hi + margin);
}

// An image box (xy least, zw greatest) widened by a pixel margin and a share of its largest
// coordinate; the unbounded box where rounding leaves no finite one.
vec4 stretch_box_with_margin(vec4 box) {
  real scale = max(max(abs(box.x), abs(box.y)), max(abs(box.z), abs(box.w)));
  real margin = kStretchMarginPx + kStretchMarginRelative * scale;
  vec4 padded = box + vec4(-margin, -margin, margin, margin);
  if (!any(isinf(padded)) && !any(isnan(padded))) return padded;
  return stretch_unbounded_box();
}

