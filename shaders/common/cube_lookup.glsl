// The environment map's lookup, in the dialect of device_dialect.h: envmap.comp compiles it and
// the CPU reference includes it (core/intersect/environment_map.cpp). Six 90-degree pinhole
// faces around one centre (`cube`, device_interface.h's CubeBlock), looked up by direction only;
// what the faces store is read through face_depth (negative: empty). cube_probes.glsl builds the
// other cube-map methods on it.

struct CubeAnswer {
  real t;
  vec3 position;
  uint texel;  // face * resolution^2 + texel
  uint reason;
  uint steps;  // texels read
};

// Face order +x, -x, +y, -y, +z, -z: the face whose axis is the direction's largest component.
uint cube_face(vec3 d) {
  vec3 a = abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x >= real(0) ? 0u : 1u;
  if (a.y >= a.z) return d.y >= real(0) ? 2u : 3u;
  return d.z >= real(0) ? 4u : 5u;
}

// The texel the unit direction d from the centre falls in: its depth (z along the face axis,
// negative where empty) and d's z along that axis (not positive: d is outside every face).
struct CubeSample {
  uint texel;
  real z;
  real depth;
};

CubeSample cube_sample(vec3 d) {
  CubeSample s;
  s.texel = 0u;
  s.depth = real(-1);
  uint f = cube_face(d);
  real res = cube.centre_resolution.w;
  s.z = dot(d, vec3(cube.forward[f]));
  if (!(s.z > real(0))) return s;
  vec2 xy = vec2(dot(d, vec3(cube.right[f])), dot(d, vec3(cube.down[f]))) / s.z;  // [-1, 1]
  vec2 pixel = (real(0.5) * res) * xy + real(0.5) * res;
  ivec2 p = clamp(ivec2(pixel), ivec2(0), ivec2(int(res) - 1));
  s.texel = f * uint(res * res) + uint(p.y) * uint(res) + uint(p.x);
  s.depth = face_depth(s.texel);
  return s;
}

// A ray's answer before anything is found.
CubeAnswer no_cube_answer(uint reason) {
  CubeAnswer a;
  a.t = real(0);
  a.position = vec3(0);
  a.texel = 0u;
  a.reason = reason;
  a.steps = 1u;
  return a;
}

// The answer for a ray from `origin` along the unit direction d: the face's surface point along
// d from the centre, as if the ray started there.
CubeAnswer cube_lookup(vec3 origin, vec3 d) {
  CubeSample s = cube_sample(d);
  if (!(s.z > real(0))) return no_cube_answer(kOutsideDomain);
  CubeAnswer a = no_cube_answer(kLeftImage);
  if (s.depth >= real(0)) {
    // Stored depth is z along the face axis.
    a.position = vec3(cube.centre_resolution) + (s.depth / s.z) * d;
    a.t = length(a.position - origin);
    a.texel = s.texel;
    a.reason = kHit;
  }
  return a;
}
