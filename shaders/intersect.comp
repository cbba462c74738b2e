#version 450
// Answers a batch of world rays with one impostor, one thread per ray. One SPIR-V per camera.
#extension GL_GOOGLE_include_directive : require
#include "camera.glsl"

layout(local_size_x = 64) in;

layout(std430, set = 0, binding = 1) readonly buffer ImpostorDepth { float impostor_depth[]; };  // negative = empty
layout(std430, set = 0, binding = 2) readonly buffer Pyramid { vec2 pyramid[]; };
layout(std430, set = 0, binding = 3) readonly buffer PyramidLevels { uvec4 pyramid_levels[]; };
layout(std430, set = 0, binding = 4) readonly buffer Rays { vec4 rays[]; };  // origin, direction pairs
layout(std430, set = 0, binding = 5) writeonly buffer Outcomes { vec4 outcomes[]; };  // t, position; texel, reason, steps
layout(std140, set = 0, binding = 6) uniform SearchBlock {
  uint method, ray_count, width, height;
  uint levels, max_steps, refine_steps, pad0;
  float stride_px, thickness, pad1, pad2;
  vec4 bounds;     // sphere centre, radius
  vec4 billboard;  // plane normal, offset
} search;

#include "common/impostor_search.glsl"

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= search.ray_count) return;
  Outcome o = run_search(search.method, rays[2u * i].xyz, normalize(rays[2u * i + 1u].xyz));
  outcomes[2u * i] = vec4(o.t, o.position);
  outcomes[2u * i + 1u] = vec4(uintBitsToFloat(o.texel), uintBitsToFloat(o.reason), uintBitsToFloat(o.steps), 0.0);
}
