#version 450
// GPU twin of EnvironmentMap::lookup: six 90-degree pinhole faces, looked up by direction only.
#extension GL_GOOGLE_include_directive : require
#include "device_interface.h"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = kEnvmapDepth) readonly buffer FaceDepth { float face_depth[]; };  // kEmptyDepth = empty
layout(std430, set = 0, binding = kEnvmapRays) readonly buffer Rays { DeviceRay rays[]; };
layout(std430, set = 0, binding = kEnvmapOutcomes) writeonly buffer Outcomes { PackedOutcome outcomes[]; };
layout(std140, set = 0, binding = kEnvmapCube) uniform CubeUniform { CubeBlock cube; };

uint cube_face(vec3 d) {
  vec3 a = abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0 ? 0u : 1u;
  if (a.y >= a.z) return d.y >= 0.0 ? 2u : 3u;
  return d.z >= 0.0 ? 4u : 5u;
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= cube.ray_count.x) return;
  vec3 origin = rays[i].origin.xyz;
  vec3 d = normalize(rays[i].direction.xyz);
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
  outcomes[i].t_position = vec4(t, position);
  outcomes[i].texel_reason_steps = uvec4(texel, reason, 1u, 0u);
}
