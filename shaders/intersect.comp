#version 450
// Answers a batch of world rays with one impostor, one thread per ray. One SPIR-V per camera, and
// one pipeline of it per search method: the method and how the camera is searched (its walk,
// whether its depth is its w) are specialization constants, so each pipeline's compiler folds
// run_search to that method's code on that camera and no method pays for another's.
#extension GL_GOOGLE_include_directive : require
#include "device_interface.h"
#include "device_dialect.h"
#include "camera.glsl"

layout(local_size_x = kRayKernelWorkgroupSize) in;
layout(constant_id = kSearchMethodConstant) const uint kSearchMethod = kHierarchical;
layout(constant_id = kSearchWalkConstant) const uint kSearchWalk = kWalkLines;
layout(constant_id = kSearchDepthIsWConstant) const bool kSearchDepthIsW = true;

layout(std430, set = 0, binding = kIntersectDepth) readonly buffer ImpostorDepth { float impostor_depth[]; };  // kEmptyDepth = empty
layout(std430, set = 0, binding = kIntersectPyramid) readonly buffer Pyramid { vec2 pyramid[]; };
layout(std430, set = 0, binding = kIntersectRays) readonly buffer Rays { DeviceRay rays[]; };
layout(std430, set = 0, binding = kIntersectOutcomes) writeonly buffer Outcomes { PackedOutcome outcomes[]; };
layout(std140, set = 0, binding = kIntersectSearch) uniform SearchUniform { SearchBlock search; };

// The search's view of the buffers (device_dialect.h).
float stored_depth(uint texel) { return impostor_depth[texel]; }
// Each level halves the one below, rounding up (core/impostor/depth_pyramid.h); its size and
// place come from the uniform block, not from a storage buffer read per cell.
int pyramid_width(int level) { return ((int(search.width) - 1) >> level) + 1; }
int pyramid_height(int level) { return ((int(search.height) - 1) >> level) + 1; }
vec2 pyramid_cell(int level, int x, int y) {
  uint offset = search.pyramid_offsets[level >> 2][level & 3];
  return pyramid[offset + uint(y) * uint(pyramid_width(level)) + uint(x)];
}

vec3 g_origin;
vec3 g_dir;

#include "common/single_piece.glsl"
#include "common/unbounded_stretch.glsl"
#include "common/impostor_search.glsl"

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= search.ray_count) return;
  Outcome o = run_search(kSearchMethod, kSearchWalk, kSearchDepthIsW, rays[i].origin.xyz, normalize(rays[i].direction.xyz));
  outcomes[i].t_position = vec4(o.t, o.position);
  outcomes[i].texel_reason_steps = uvec4(o.texel, o.reason, o.steps, o.cells + o.steps);
}
