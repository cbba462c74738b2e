// The environment map's lookup, in the dialect of device_dialect.h: envmap.comp compiles it and
// the CPU reference includes it (core/intersect/environment_map.cpp). Six 90-degree pinhole
// faces around one centre (`cube`, device_interface.h's CubeBlock), looked up by direction only;
// what the faces store is read through face_depth (negative: empty).

struct CubeAnswer {
  real t;
  vec3 position;
  uint texel;  // face * resolution^2 + texel
  uint reason;
};

// Face order +x, -x, +y, -y, +z, -z: the face whose axis is the direction's largest component.
uint cube_face(vec3 d) {
  vec3 a = abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x >= real(0) ? 0u : 1u;
  if (a.y >= a.z) return d.y >= real(0) ? 2u : 3u;
  return d.z >= real(0) ? 4u : 5u;
}

// The answer for a ray from `origin` along the unit direction d: the face's surface point along
// d from the centre, as if the ray started there.
CubeAnswer cube_lookup(vec3 origin, vec3 d) {
  CubeAnswer a;
  a.t = real(0);
  a.position = vec3(0);
  a.texel = 0u;
  a.reason = kLeftImage;
  uint f = cube_face(d);
  real res = cube.centre_resolution.w;
  real z = dot(d, vec3(cube.forward[f]));
  if (!(z > real(0))) {
    a.reason = kOutsideDomain;
    return a;
  }
  vec2 xy = vec2(dot(d, vec3(cube.right[f])), dot(d, vec3(cube.down[f]))) / z;  // [-1, 1]
  vec2 pixel = (real(0.5) * res) * xy + real(0.5) * res;
  ivec2 p = clamp(ivec2(pixel), ivec2(0), ivec2(int(res) - 1));
  uint texel = f * uint(res * res) + uint(p.y) * uint(res) + uint(p.x);
  real depth = face_depth(texel);
  if (depth >= real(0)) {
    // Stored depth is z along the face axis.
    a.position = vec3(cube.centre_resolution) + (depth / z) * d;
    a.t = length(a.position - origin);
    a.texel = texel;
    a.reason = kHit;
  }
  return a;
}
