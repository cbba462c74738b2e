// GPU twin of core/scene/shading.h.
vec3 shade(vec3 albedo, vec3 normal) {
  const vec3 light = normalize(vec3(0.4, 0.8, 0.45));
  return albedo * (0.25 + 0.75 * abs(dot(normal, light)));
}
