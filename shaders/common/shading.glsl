// The colour a surface sample gets, in the dialect of device_dialect.h: the capture kernel runs
// it and so do ground truth and exact capture (core/scene/shading.h), so that images compare.
// Two-sided: mesh winding from files is not reliable.
vec3 shade(vec3 albedo, vec3 normal) {
  vec3 light = normalize(vec3(real(0.4), real(0.8), real(0.45)));
  return albedo * (real(0.25) + real(0.75) * abs(dot(normal, light)));
}
