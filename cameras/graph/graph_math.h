#pragma once
// The graph camera's queries, the text its kernels run (shaders/cameras/graph.glsl), included
// here in a class template over the camera's precision, and the one function that fills its
// block, for the kernels (float) and for this class (T) alike.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "cameras/graph/graph_frusta.h"
#include "cameras/pinhole/pinhole.h"
#include "shaders/device_dialect.h"
#include "shaders/device_interface.h"
#include "util/error.h"

namespace occam {
namespace device_math {

template <typename T>
struct GraphMath {
  OCCAM_DIALECT_TYPES(T)
  // device::GraphBlock and its tables, in T.
  OCCAM_BLOCK(GraphNodeBlock, OCCAM_GRAPH_NODE_MEMBERS);
  OCCAM_BLOCK(GraphPieceBlock, OCCAM_GRAPH_PIECE_MEMBERS);
  OCCAM_BLOCK(GraphBlock, OCCAM_GRAPH_MEMBERS);
  GraphBlock cam{};
  // The kernels' specialization constants (GraphCamera::shader_constants).
  int kGraphPieces = 0, kGraphClips = 0, kGraphChain = 0;
  static constexpr int CAM_MAX_SPANS = kGraphMaxPieces;
  real graph_epsilon() const { return std::numeric_limits<T>::epsilon(); }

#undef OCCAM_CAMERA_GLSL  // the text's kernel guard: each camera's math includes its own text
#include "shaders/cameras/graph.glsl"
};

}  // namespace device_math

// Fills a GraphBlock (GraphMath<T>::GraphBlock, or such a block in another precision): the root
// pinhole's members, the counts, and the node and piece tables (unused slots stay zero).
template <typename T, typename Block>
void write_graph_block(const GraphFrusta<T>& g, const PinholeCamera<T>& root, Block& block) {
  using V = decltype(block.counts);
  using S = typename V::value_type;
  const auto plane = [](const Vec4<T>& v) { return V(v); };
  root.write_pinhole_members(block);
  block.counts = V(S(g.nodes.size()), S(g.pieces.size()), S(g.guard_px), S(0));
  for (size_t i = 0; i < g.nodes.size(); ++i) {
    const GraphNode<T>& n = g.nodes[i];
    auto& b = block.nodes[i];
    b.eye_exit = V(Vec3<S>(n.eye), S(int(n.exit)));
    b.entry = plane(n.entry);
    b.exit_plane = plane(n.exit_plane);
    b.links = V(S(n.child[0]), S(n.child[1]), S(n.has_entry ? 1 : 0), S(0));
    b.seam = plane(n.seam);
  }
  for (size_t i = 0; i < g.pieces.size(); ++i) {
    const GraphPiece<T>& p = g.pieces[i];
    auto& b = block.pieces[i];
    for (size_t k = 0; k < p.rows.size(); ++k) b.rows[k] = plane(p.rows[k]);
    b.counts = V(S(p.clip_count), S(p.chain_count), S(p.node), S(0));
    for (size_t k = 0; k < p.clips.size(); ++k) b.clips[k] = plane(p.clips[k]);
    for (int k = 0; k < p.chain_count; ++k) b.chain[k / 4][k % 4] = S(p.chain[size_t(k)]);
  }
}

// The queries over `g`: its block in T, and the loop bounds the kernels get as constants.
template <typename T>
device_math::GraphMath<T> make_graph_math(const GraphFrusta<T>& g, const PinholeCamera<T>& root) {
  device_math::GraphMath<T> m;
  if (g.nodes.size() > size_t(device::kGraphMaxNodes) ||
      g.pieces.size() > size_t(device::kGraphMaxPieces))
    throw Error("a graph camera has at most " + std::to_string(device::kGraphMaxNodes) +
                " nodes and " + std::to_string(device::kGraphMaxPieces) + " frusta");
  write_graph_block(g, root, m.cam);
  m.kGraphPieces = int(g.pieces.size());
  for (const GraphPiece<T>& p : g.pieces) {
    m.kGraphClips = std::max(m.kGraphClips, p.clip_count);
    m.kGraphChain = std::max(m.kGraphChain, p.chain_count);
  }
  return m;
}

// The polyline of `pixel` from the root pinhole's straight ray through it (`root`), every leg of
// it, by the text's graph_step. Follows `path` (root first) when given and stops in its last
// node; otherwise picks split sides as graph_step does.
template <typename T>
PixelRay<T> walk_graph_ray(device_math::GraphMath<T>& math, const Vec2<T>& pixel,
                           const RaySegment<T>& root, const std::vector<int>* path = nullptr) {
  const T near = math.cam.eye_near.w, far = math.cam.right_far.w;
  PixelRay<T> ray;
  ray.depth_begin = near;
  ray.depth_end = far;
  Vec3<T> origin = root.origin, per_depth = root.per_depth;
  T begin = near;
  int node = 0;
  for (size_t step = 0; step < 2 * device::kGraphMaxNodes && (!path || step + 1 < path->size());
       ++step) {
    if (ray.segment_count + 1 >= PixelRay<T>::kMaxSegments) break;
    const int side = path ? ((*path)[step + 1] == int(math.cam.nodes[node].links.x) ? 0 : 1) : -1;
    const Vec3<T> leg_origin = origin, leg_per_depth = per_depth;
    const T leg_begin = begin;
    const int moved = math.graph_step(node, pixel, origin, per_depth, begin, side);
    if (moved == 0) break;
    if (moved == 2 && begin > leg_begin)
      ray.segments[size_t(ray.segment_count++)] = {leg_origin, leg_per_depth, leg_begin, begin};
  }
  ray.segments[size_t(ray.segment_count++)] = {origin, per_depth, begin, far};
  return ray;
}

}  // namespace occam
