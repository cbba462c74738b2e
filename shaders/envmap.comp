#version 450
// GPU twin of EnvironmentMap::lookup: six 90-degree pinhole faces, looked up by direction only.
layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 0) readonly buffer FaceDepth { float face_depth[]; };  // negative = empty
layout(std430, set = 0, binding = 1) readonly buffer Rays { vec4 rays[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Outcomes { vec4 outcomes[]; };
layout(std140, set = 0, binding = 3) uniform Cube {
  vec4 centre_resolution;  // xyz centre, w face resolution
  vec4 right[6];
  vec4 down[6];
  vec4 forward[6];
  uvec4 ray_count;
} cube;

const uint kHit = 0u, kLeftImage = 1u, kOutsideDomain = 3u;

uint cube_face(vec3 d) {
  vec3 a = abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0 ? 0u : 1u;
  if (a.y >= a.z) return d.y >= 0.0 ? 2u : 3u;
  return d.z >= 0.0 ? 4u : 5u;
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= cube.ray_count.x) return;
  vec3 origin = rays[2u * i].xyz;
  vec3 d = normalize(rays[2u * i + 1u].xyz);
  uint f = cube_face(d);
  float res = cube.centre_resolution.w;
  float z = dot(d, cube.forward[f].xyz);
  vec2 xy = vec2(dot(d, cube.right[f].xyz), dot(d, cube.down[f].xyz)) / z;  // in [-1, 1] on the face
  vec2 pixel = (0.5 * res) * xy + 0.5 * res;
  uint reason = kLeftImage;
  vec3 position = vec3(0.0);
  float t = 0.0;
  uint texel = 0u;
  if (!(z > 0.0)) {
    reason = kOutsideDomain;
  } else {
    ivec2 p = clamp(ivec2(pixel), ivec2(0), ivec2(int(res) - 1));
    uint local = uint(p.y) * uint(res) + uint(p.x);
    float depth = face_depth[f * uint(res * res) + local];
    if (depth >= 0.0) {
      position = cube.centre_resolution.xyz + (depth / z) * d;
      t = length(position - origin);
      texel = f * uint(res * res) + local;
      reason = kHit;
    }
  }
  outcomes[2u * i] = vec4(t, position);
  outcomes[2u * i + 1u] = vec4(uintBitsToFloat(texel), uintBitsToFloat(reason), uintBitsToFloat(1u), 0.0);
}
