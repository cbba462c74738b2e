#version 450
// The cube-map methods (core/intersect/environment_map.h): one thread per ray, the lookup of
// common/cube_probes.glsl that cube.lookup names.
#extension GL_GOOGLE_include_directive : require
#include "device_interface.h"
#include "device_dialect.h"

layout(local_size_x = kRayKernelWorkgroupSize) in;

layout(std430, set = 0, binding = kEnvmapDepth) readonly buffer FaceDepth { float face_depths[]; };  // kEmptyDepth = empty
layout(std430, set = 0, binding = kEnvmapRays) readonly buffer Rays { DeviceRay rays[]; };
layout(std430, set = 0, binding = kEnvmapOutcomes) writeonly buffer Outcomes { PackedOutcome outcomes[]; };
layout(std140, set = 0, binding = kEnvmapCube) uniform CubeUniform { CubeBlock cube; };

float face_depth(uint texel) { return face_depths[texel]; }

#include "common/cube_lookup.glsl"
#include "common/cube_probes.glsl"

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= cube.ray_count.x) return;
  CubeAnswer a = cube_answer(rays[i].origin.xyz, normalize(rays[i].direction.xyz));
  outcomes[i].t_position = vec4(a.t, a.position);
  outcomes[i].texel_reason_steps = uvec4(a.texel, a.reason, a.steps, 0u);
}
