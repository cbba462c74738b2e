// The host/device interface: the constants, table sizes and block layouts that the C++ host and
// the GLSL kernels must agree on, written once. The text is the common subset of C++20 and GLSL
// 4.50: C++ includes it as "shaders/device_interface.h" (namespace occam::device, with GLM types
// for the GLSL ones), the kernels as "device_interface.h".
//
// Blocks hold only 4-byte scalars and 16-byte vec4 / uvec4, with every vec4 on a 16-byte
// boundary, so that std140 (uniform) and std430 (storage) lay them out as a C++ compiler does
// without padding. The static_asserts below pin the C++ side; tests/layout/device_layout_test.cpp
// compares every block with the SPIR-V's own reflection.
#ifndef OCCAM_DEVICE_INTERFACE_H
#define OCCAM_DEVICE_INTERFACE_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "shaders/block_layout.h"

namespace occam::device {
using uint = uint32_t;
using real = float;  // the kernels' scalar (device_dialect.h)
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
#define OCCAM_CONST inline constexpr
#else
#define OCCAM_CONST const
#ifndef real
#define real float
#endif
#endif

// Search methods (occam::Method); intersect.comp's kSearchMethodConstant holds one.
OCCAM_CONST uint kBillboard = 0u, kEnvmap = 1u, kLinearBinary = 2u, kDda = 3u, kCurve = 4u,
                 kHierarchical = 5u, kParallaxCube = 6u, kDistanceImpostor = 7u;
// parallax_cube's proxy shapes (CubeBlock::lookup.y).
OCCAM_CONST uint kProxySphere = 0u, kProxyBox = 1u;
// distance_impostor's march to a bracket before its secant steps: this many equal steps from the
// ray's origin to where it leaves the sphere of the farthest stored distance.
OCCAM_CONST uint kDistanceMarchSteps = 16u;
// Why a ray's search stopped (occam::EndReason); PackedOutcome::texel_reason_steps.y holds one.
OCCAM_CONST uint kHit = 0u, kLeftImage = 1u, kOutOfSteps = 2u, kOutsideDomain = 3u, kRejected = 4u,
                 kMissedBounds = 5u;

// The stored depth of an empty texel in the depth buffers the kernels read (any negative value
// reads as empty).
OCCAM_CONST float kEmptyDepth = -1.0f;
// A probe's depth gap where it sees no surface: below every real gap. Finite, since GLSL gives
// no infinity literal and its implementations may not keep one.
OCCAM_CONST float kNoSurface = -3.0e38f;
// The min and max of a depth pyramid cell that covers no texel.
OCCAM_CONST float kEmptyMin = 3.0e38f;
OCCAM_CONST float kEmptyMax = -3.0e38f;

// hierarchical's walk of the min-max pyramid (shaders/common/pyramid_walk.glsl): run_search's
// `walk` (hierarchical_walk, core/intersect/method.h) says how a camera's rays are walked.
// kWalkGrouped: curve's samples in groups (curved rays without a stretch bound); kWalkLines: piece
// by piece along image lines (perspective_dda cameras); kWalkStretches: stretch by stretch through
// the camera's cam_stretch_bound (CameraCaps::stretch_bound, shaders/common/stretch_walk.glsl).
OCCAM_CONST uint kWalkGrouped = 0u, kWalkLines = 1u, kWalkStretches = 2u;
// How far inside a tile's ends its probes sit, in pixels along the line (at most a quarter of
// the tile).
OCCAM_CONST float kWalkNudgePx = 1.0f / 64.0f;
// How far past a cell's entry the walk looks up the cell, in pixels along the line: above the
// float rounding of a pixel position; a texel the line crosses for less is taken with the next.
OCCAM_CONST float kWalkLookupPx = 1.0e-3f;
// The relative margin by which a cell must clear the ray's depth interval to be skipped, above
// the rounding that separates the line's depth from a probe's.
OCCAM_CONST float kWalkDepthMargin = 1.0e-5f;
// The stretch walk marches curve's steps over a stretch whose image box is at most this wide, in
// pixels, or no longer than this share of the ray's bounded span (where the bound cannot shrink:
// a ray whose image jumps across a SPOC's hole).
OCCAM_CONST float kStretchFinestPx = 2.0f;
OCCAM_CONST float kStretchFinestShare = 1.0f / 65536.0f;
// How far a camera's stretch bound reaches past its computed box, in pixels and as a share of the
// box's coordinates: above the float rounding that separates it from a probe's projection.
OCCAM_CONST float kStretchMarginPx = 1.0e-3f;
OCCAM_CONST float kStretchMarginRelative = 1.0e-5f;
// The most levels a depth pyramid the kernels read may have (SearchBlock::pyramid_offsets): an
// impostor of up to 2^15 texels a side.
OCCAM_CONST int kPyramidMaxLevels = 16;
// Cells a walk may test per allowed step (IntersectParams::max_steps) before it gives up.
OCCAM_CONST int kWalkCellsPerStep = 4;

// The graph camera's table sizes: GraphBlock holds this many nodes and pieces, each piece this
// many clip planes and chain nodes.
OCCAM_CONST int kGraphMaxNodes = 16, kGraphMaxPieces = 16, kGraphMaxClips = 8, kGraphMaxChain = 7;

// The graph camera's specialization constants (GraphCamera::shader_constants): its piece count
// and the largest clip and chain counts of its pieces.
OCCAM_CONST int kGraphPiecesConstant = 0, kGraphClipsConstant = 1, kGraphChainConstant = 2,
                kGraphConstantCount = 3;

// intersect.comp's specialization constants: the search method its pipeline runs (GpuIntersector
// builds one pipeline per method) and how the camera is searched (run_search's walk and
// depth_is_w), so that the compiler keeps the code of that method on that camera alone. Far above
// the ids a camera's own constants take (0, 1, ...: Camera::shader_constants).
OCCAM_CONST int kSearchMethodConstant = 64, kSearchWalkConstant = 65, kSearchDepthIsWConstant = 66;

// Threads a workgroup of the one-thread-per-ray kernels (intersect.comp, envmap.comp); the host
// dispatches ceil(rays / this) groups.
OCCAM_CONST int kRayKernelWorkgroupSize = 64;

// Descriptor bindings (set 0). Every camera kernel reads the camera's block at kCameraBinding.
OCCAM_CONST int kCameraBinding = 0;
// intersect.comp.
OCCAM_CONST int kIntersectCamera = kCameraBinding, kIntersectDepth = 1, kIntersectPyramid = 2,
                kIntersectRays = 3, kIntersectOutcomes = 4, kIntersectSearch = 5,
                kIntersectBindings = 6;
// envmap.comp.
OCCAM_CONST int kEnvmapDepth = 0, kEnvmapRays = 1, kEnvmapOutcomes = 2, kEnvmapCube = 3,
                kEnvmapBindings = 4;
// capture.vert and capture.frag.
OCCAM_CONST int kCaptureCamera = kCameraBinding, kCaptureNormals = 1, kCaptureObjects = 2,
                kCaptureAlbedo = 3, kCaptureParents = 4, kCapturePeel = 5, kCaptureBindings = 6;
// Depth peeling: a fragment within this share of its depth from the depth the previous layer
// holds at its texel is that layer's surface again, not the next one behind it.
OCCAM_CONST float kPeelRelativeGap = 1.0e-5f;

// Every block is declared once, as a member list MEMBERS(M, A) that names each member M(type,
// name) or, for an array, A(type, name, count). OCCAM_BLOCK(Name, MEMBERS) declares the struct on
// both sides from it and, in C++, Name::block_layout(): the members' offsets and sizes, which
// tests/layout/device_layout_test.cpp holds to each kernel's reflection. A C++ class that needs
// the same members in its own precision declares them with OCCAM_DECLARE_MEMBERS(MEMBERS).
#define OCCAM_DECLARE_MEMBER(type, name) type name;
#define OCCAM_DECLARE_ARRAY(type, name, count) type name[count];
#define OCCAM_DECLARE_MEMBERS(MEMBERS) MEMBERS(OCCAM_DECLARE_MEMBER, OCCAM_DECLARE_ARRAY)
#ifdef __cplusplus
#define OCCAM_LAYOUT_MEMBER(type, name) \
  ::occam::device::member_layout<type>(#name, offsetof(OccamBlock, name), sizeof(OccamBlock::name)),
#define OCCAM_LAYOUT_ARRAY(type, name, count) OCCAM_LAYOUT_MEMBER(type, name)
#define OCCAM_BLOCK(Name, MEMBERS)                                                      \
  struct Name {                                                                         \
    OCCAM_DECLARE_MEMBERS(MEMBERS)                                                      \
    static ::occam::device::BlockLayout block_layout() {                                \
      using OccamBlock = Name;                                                          \
      return {#Name, sizeof(Name), {MEMBERS(OCCAM_LAYOUT_MEMBER, OCCAM_LAYOUT_ARRAY)}}; \
    }                                                                                   \
  }
#else
#define OCCAM_BLOCK(Name, MEMBERS) \
  struct Name {                    \
    OCCAM_DECLARE_MEMBERS(MEMBERS) \
  }
#endif

// One world ray of a batch (storage buffer Rays).
#define OCCAM_DEVICE_RAY_MEMBERS(M, A) \
  M(vec4, origin)    /* xyz */         \
  M(vec4, direction) /* xyz, not necessarily unit */
OCCAM_BLOCK(DeviceRay, OCCAM_DEVICE_RAY_MEMBERS);

// One ray's answer (storage buffer Outcomes).
// texel_reason_steps: texel, end reason, steps, cells (texels and pyramid cells read).
#define OCCAM_PACKED_OUTCOME_MEMBERS(M, A)          \
  M(vec4, t_position) /* x t, yzw world position */ \
  M(uvec4, texel_reason_steps)
OCCAM_BLOCK(PackedOutcome, OCCAM_PACKED_OUTCOME_MEMBERS);

// intersect.comp's search knobs and target (filled by fill_search_block,
// core/intersect/search_block.h, for the kernels and for the CPU reference in its precision).
// Level l of the pyramid (DepthPyramid) holds its (min, max) cells at
// pyramid[offset + y * width + x], offset pyramid_offsets[l / 4][l % 4].
#define OCCAM_SEARCH_MEMBERS(M, A)               \
  M(uint, ray_count)                             \
  M(uint, width)                                 \
  M(uint, height)                                \
  M(uint, levels)                                \
  M(uint, max_steps)                             \
  M(uint, refine_steps)                          \
  M(real, stride_px)                             \
  M(real, thickness)                             \
  M(vec4, bounds)    /* sphere centre, radius */ \
  M(vec4, billboard) /* plane normal, offset */  \
  A(uvec4, pyramid_offsets, kPyramidMaxLevels / 4)
OCCAM_BLOCK(SearchBlock, OCCAM_SEARCH_MEMBERS);

// envmap.comp's cube: six 90-degree pinhole faces around one centre, and how it is looked up.
#define OCCAM_CUBE_MEMBERS(M, A)                                                \
  M(vec4, centre_resolution) /* xyz centre, w face resolution */                \
  A(vec4, right, 6)                                                             \
  A(vec4, down, 6)                                                              \
  A(vec4, forward, 6)                                                           \
  M(uvec4, ray_count)                                                           \
  M(uvec4, lookup)           /* x method, y proxy shape, z secant iterations */ \
  M(vec4, proxy_centre_size) /* parallax_cube: centre, sphere radius */         \
  M(vec4, proxy_half_extent) /* parallax_cube: box half extents */              \
  M(vec4, reach)             /* x the farthest stored distance from the centre */
OCCAM_BLOCK(CubeBlock, OCCAM_CUBE_MEMBERS);

// capture.frag's push constants: the first triangle of the draw (gl_PrimitiveID restarts at
// every draw) and, for depth peeling, the image width the previous layer's depths are laid out
// in (0: no peeling).
#define OCCAM_CAPTURE_PUSH_MEMBERS(M, A) M(uint, first_triangle) M(uint, peel_width)
OCCAM_BLOCK(CapturePush, OCCAM_CAPTURE_PUSH_MEMBERS);

// The planar pinhole's camera members, which the blocks of cameras built on a pinhole begin
// with (common/view_frame.glsl and common/pinhole_math.glsl read them).
#define OCCAM_PINHOLE_MEMBERS(M, A)                  \
  M(vec4, eye_near)   /* xyz eye, w near */          \
  M(vec4, right_far)  /* xyz right axis, w far */    \
  M(vec4, down)       /* xyz image-down axis */      \
  M(vec4, forward)    /* xyz optical axis */         \
  M(vec4, intrinsics) /* fx, fy, cx, cy in pixels */ \
  M(vec4, image)      /* width, height */

// cameras/pinhole.
OCCAM_BLOCK(PinholeBlock, OCCAM_PINHOLE_MEMBERS);

// cameras/spoc: the reference pinhole, then the distortion.
#define OCCAM_SPOC_MEMBERS(M, A)                                                \
  OCCAM_PINHOLE_MEMBERS(M, A)                                                   \
  M(vec4, pole) /* pole pixel xy, displacement D (px), falloff radius R (px) */ \
  M(vec4, ramp) /* z_s, z_e, profile (0 linear, 1 bump), pole depth */
OCCAM_BLOCK(SpocBlock, OCCAM_SPOC_MEMBERS);

// cameras/orthographic.
#define OCCAM_ORTHOGRAPHIC_MEMBERS(M, A)                                            \
  M(vec4, eye_near)  /* xyz point on the image plane at the image centre, w near */ \
  M(vec4, right_far) /* xyz right axis, w far */                                    \
  M(vec4, down)      /* xyz image-down axis */                                      \
  M(vec4, forward)   /* xyz viewing direction */                                    \
  M(vec4, scale)     /* pixels per world unit, width, height */
OCCAM_BLOCK(OrthographicBlock, OCCAM_ORTHOGRAPHIC_MEMBERS);

// cameras/graph: one node of the graph.
#define OCCAM_GRAPH_NODE_MEMBERS(M, A)                                                 \
  M(vec4, eye_exit)   /* xyz eye, w exit (0 none, 1 continue into child 0, 2 split) */ \
  M(vec4, entry)      /* bend and merge nodes begin where dot(n, x) + w >= 0 */        \
  M(vec4, exit_plane) /* continue: the child's entry; split: child 0 where >= 0 */     \
  M(vec4, links)      /* child 0, child 1, has entry */                                \
  M(vec4, seam)       /* split: child 0 where dot(xy, pixel - zw) >= 0; 0: by direction */
OCCAM_BLOCK(GraphNodeBlock, OCCAM_GRAPH_NODE_MEMBERS);

// cameras/graph: one frustum (piece).
#define OCCAM_GRAPH_PIECE_MEMBERS(M, A)                           \
  A(vec4, rows, 3) /* world -> (u w, v w, w) of the root image */ \
  M(vec4, counts)  /* clip count, chain count, node */            \
  A(vec4, clips, kGraphMaxClips)                                  \
  A(vec4, chain, (kGraphMaxChain + 3) / 4) /* nodes with an entry along the path, deepest first */
OCCAM_BLOCK(GraphPieceBlock, OCCAM_GRAPH_PIECE_MEMBERS);

// cameras/graph: the root pinhole, the counts, then fixed-size node and piece tables.
#define OCCAM_GRAPH_MEMBERS(M, A)                           \
  OCCAM_PINHOLE_MEMBERS(M, A)                               \
  M(vec4, counts) /* nodes, pieces, guard band in pixels */ \
  A(GraphNodeBlock, nodes, kGraphMaxNodes)                  \
  A(GraphPieceBlock, pieces, kGraphMaxPieces)
OCCAM_BLOCK(GraphBlock, OCCAM_GRAPH_MEMBERS);

#ifdef __cplusplus
// The std140 offsets, as the rules give them; the reflection test checks the compiler agrees.
static_assert(sizeof(DeviceRay) == 32 && offsetof(DeviceRay, direction) == 16);
static_assert(sizeof(PackedOutcome) == 32 && offsetof(PackedOutcome, texel_reason_steps) == 16);
static_assert(offsetof(SearchBlock, max_steps) == 16 && offsetof(SearchBlock, thickness) == 28);
static_assert(offsetof(SearchBlock, bounds) == 32 && offsetof(SearchBlock, billboard) == 48);
static_assert(offsetof(SearchBlock, pyramid_offsets) == 64);
static_assert(sizeof(SearchBlock) == 64 + 4 * kPyramidMaxLevels);
static_assert(kGraphConstantCount <= kSearchMethodConstant);
static_assert(offsetof(CubeBlock, right) == 16 && offsetof(CubeBlock, down) == 112);
static_assert(offsetof(CubeBlock, forward) == 208 && offsetof(CubeBlock, ray_count) == 304);
static_assert(offsetof(CubeBlock, lookup) == 320 && offsetof(CubeBlock, reach) == 368);
static_assert(sizeof(CubeBlock) == 384);
static_assert(sizeof(CapturePush) == 8 && offsetof(CapturePush, peel_width) == 4);
static_assert(offsetof(PinholeBlock, intrinsics) == 64 && sizeof(PinholeBlock) == 96);
static_assert(offsetof(SpocBlock, pole) == 96 && offsetof(SpocBlock, ramp) == 112);
static_assert(sizeof(SpocBlock) == 128);
static_assert(offsetof(OrthographicBlock, scale) == 64 && sizeof(OrthographicBlock) == 80);
static_assert(sizeof(GraphNodeBlock) == 80 && offsetof(GraphNodeBlock, links) == 48);
static_assert(offsetof(GraphPieceBlock, counts) == 48 && offsetof(GraphPieceBlock, clips) == 64);
static_assert(offsetof(GraphPieceBlock, chain) == 64 + 16 * kGraphMaxClips);
static_assert(sizeof(GraphPieceBlock) == 64 + 16 * kGraphMaxClips + 32);
static_assert(offsetof(GraphBlock, counts) == 96 && offsetof(GraphBlock, nodes) == 112);
static_assert(offsetof(GraphBlock, pieces) == 112 + 80 * kGraphMaxNodes);
static_assert(sizeof(GraphBlock) == 112 + 80 * kGraphMaxNodes + 224 * kGraphMaxPieces);

// The blocks no camera owns, for the layout test; each camera's own come through its registry
// entry (CameraEntry::block_layouts).
inline std::vector<BlockLayout> shared_block_layouts() {
  return {DeviceRay::block_layout(), PackedOutcome::block_layout(), SearchBlock::block_layout(),
          CubeBlock::block_layout(), CapturePush::block_layout()};
}
}  // namespace occam::device
#endif

#undef OCCAM_CONST
#endif
