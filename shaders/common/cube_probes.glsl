// The cube-map methods besides envmap, on cube_lookup.glsl's faces (include it first), in the
// dialect of device_dialect.h: parallax_cube corrects the lookup's direction through a proxy of
// the object, distance_impostor searches the ray against the faces read as distances from the
// centre. cube_answer runs the method `cube.lookup.x` names.

// Where the ray meets the axis-aligned slab [lo, hi] of one axis, narrowing [t0, t1] (emptying
// it where a parallel ray lies outside).
void clip_to_slab(real o, real d, real lo, real hi, INOUT(real) t0, INOUT(real) t1) {
  if (abs(d) < real(1e-12)) {
    if (o < lo || o > hi) t1 = real(-1);
    return;
  }
  real a = (lo - o) / d;
  real b = (hi - o) / d;
  t0 = max(t0, min(a, b));
  t1 = min(t1, max(a, b));
}

// The ray's parameter where it meets parallax_cube's proxy: its entry, or its exit where it
// starts inside; negative where it misses.
real proxy_hit(vec3 o, vec3 d) {
  vec3 c = vec3(cube.proxy_centre_size);
  real t0 = real(-3.0e38);
  real t1 = real(3.0e38);
  if (cube.lookup.y == kProxyBox) {
    vec3 h = vec3(cube.proxy_half_extent);
    clip_to_slab(o.x, d.x, c.x - h.x, c.x + h.x, t0, t1);
    clip_to_slab(o.y, d.y, c.y - h.y, c.y + h.y, t0, t1);
    clip_to_slab(o.z, d.z, c.z - h.z, c.z + h.z, t0, t1);
    if (t0 > t1) return real(-1);
  } else {
    vec3 oc = o - c;
    real r = cube.proxy_centre_size.w;
    real b = dot(oc, d);
    real disc = b * b - (dot(oc, oc) - r * r);
    if (disc < real(0)) return real(-1);
    real s = sqrt(disc);
    t0 = -b - s;
    t1 = -b + s;
  }
  if (t1 < real(0)) return real(-1);
  return t0 >= real(0) ? t0 : t1;
}

// parallax_cube: the cube looked up from its centre towards where the ray meets the proxy.
CubeAnswer parallax_lookup(vec3 origin, vec3 d) {
  real t = proxy_hit(origin, d);
  if (t < real(0)) return no_cube_answer(kMissedBounds);
  vec3 toward = origin + t * d - vec3(cube.centre_resolution);
  real len = length(toward);
  return cube_lookup(origin, len > real(0) ? toward / len : d);
}

// The point's distance from the centre over the distance the cube stores in its direction (0
// where it stores nothing there), and the texel read.
real distance_ratio(vec3 p, OUT(uint) texel) {
  vec3 l = p - vec3(cube.centre_resolution);
  real len = length(l);
  texel = 0u;
  if (!(len > real(0))) return real(0);
  CubeSample s = cube_sample(l / len);
  texel = s.texel;
  if (!(s.z > real(0)) || !(s.depth > real(0))) return real(0);
  return len * s.z / s.depth;  // the stored distance is depth / z
}

// distance_impostor: equal steps from the origin to where the ray leaves the sphere of the
// farthest stored distance find the first pair of points whose ratio crosses 1 (in front, then
// behind the stored surface); the secant of the ratio, cube.lookup.z times, narrows that pair.
CubeAnswer distance_search(vec3 origin, vec3 d) {
  vec3 oc = origin - vec3(cube.centre_resolution);
  real reach = cube.reach.x;
  real b = dot(oc, d);
  real disc = b * b - (dot(oc, oc) - reach * reach);
  if (!(disc > real(0))) return no_cube_answer(kMissedBounds);
  real t_far = -b + sqrt(disc);
  real t_near = max(-b - sqrt(disc), real(0));
  if (!(t_far > t_near)) return no_cube_answer(kMissedBounds);
  real step = (t_far - t_near) / real(kDistanceMarchSteps);
  uint texel = 0u;
  real ta = t_near;
  real ra = distance_ratio(origin + ta * d, texel);
  real tb = ta;
  real rb = ra;
  CubeAnswer a = no_cube_answer(kLeftImage);
  bool bracketed = false;
  uint behind = 0u;  // the texel of tb's point, which lies behind a stored surface
  for (uint i = 1u; i <= kDistanceMarchSteps && !bracketed; ++i) {
    tb = t_near + real(i) * step;
    rb = distance_ratio(origin + tb * d, texel);
    a.steps += 1u;
    bracketed = ra < real(1) && rb >= real(1);
    behind = texel;
    if (!bracketed) {
      ta = tb;
      ra = rb;
    }
  }
  if (!bracketed) return a;
  real t = tb;
  real r = rb;
  for (uint k = 0u; k < cube.lookup.z; ++k) {
    t = ta + (tb - ta) * (real(1) - ra) / (rb - ra);
    r = distance_ratio(origin + t * d, texel);
    a.steps += 1u;
    if (r < real(1)) {
      ta = t;
      ra = r;
    } else {
      tb = t;
      rb = r;
      behind = texel;
    }
  }
  // The last estimate, with the texel of a stored surface: its own, or where it looked past the
  // surface's silhouette (nothing stored), that of the pair's end behind the surface.
  a.t = t;
  a.position = origin + t * d;
  a.texel = r > real(0) ? texel : behind;
  a.reason = kHit;
  return a;
}

CubeAnswer cube_answer(vec3 origin, vec3 d) {
  if (cube.lookup.x == kParallaxCube) return parallax_lookup(origin, d);
  if (cube.lookup.x == kDistanceImpostor) return distance_search(origin, d);
  return cube_lookup(origin, d);
}
