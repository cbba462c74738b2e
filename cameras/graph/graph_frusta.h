#pragma once
// The frusta of a graph camera as its queries read them, in float or double: the nodes of the
// graph (an eye each, an entry plane for bend and merge nodes, and how each one ends) and the
// pieces (one frustum per root-to-node path: a projective matrix to the root image and the planes
// that bound it). frustum_graph.cpp builds and validates them; the queries the kernels answer
// are shaders/cameras/graph.glsl (graph_math.h), which walks the pixel ray's polyline too.
//
// Planes are vec4 forms (n, w): a point x is on the inside when dot(n, x) + w >= 0.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "cameras/camera.h"
#include "shaders/device_interface.h"

namespace occam {

enum class GraphExit { kNone = 0, kContinue = 1, kSplit = 2 };  // kContinue: a bend or a merge

template <typename T>
struct GraphNode {
  Vec3<T> eye{0};
  bool has_entry = false;
  Vec4<T> entry{0};  // bend and merge nodes begin beyond this plane
  GraphExit exit = GraphExit::kNone;
  std::array<int, 2> child = {-1, -1};
  Vec4<T> exit_plane{0};  // kContinue: the child's entry; kSplit: through the eye, child 0 inside
  // kSplit: the split's line in the image, child 0 where dot(xy, pixel - zw) >= 0 (xy a unit
  // normal, zw a point of it, so float subtracts near points exactly); 0 where the node has no
  // one line (two paths reach it) and rays take the side their leg's direction gives.
  Vec4<T> seam{0};
};

template <typename T>
struct GraphPiece {
  // The sizes of graph.glsl's tables (device::GraphPieceBlock).
  static constexpr int kMaxClips = device::kGraphMaxClips, kMaxChain = device::kGraphMaxChain;
  int node = 0;
  std::array<Vec4<T>, 3> rows{};  // world point -> (u w, v w, w) of the root image
  int clip_count = 0;
  std::array<Vec4<T>, kMaxClips> clips{};  // root near, entries, split sides, the exit
  int chain_count = 0;
  std::array<int, kMaxChain> chain{};  // the path's nodes with an entry, deepest first
};

template <typename T>
struct GraphFrusta {
  Vec3<T> root_eye{0}, root_forward{0, 0, 1};
  T near = 0, far = 0;
  int width = 0, height = 0;
  T guard_px = 1;  // frusta cover the image and this band around it
  std::vector<GraphNode<T>> nodes;
  std::vector<GraphPiece<T>> pieces;

  template <typename U>
  GraphFrusta<U> cast() const;
  // The same frusta moved by `by`: built around the root eye, where the planes' offsets are
  // small, then placed in the world (frustum_graph.h says why).
  GraphFrusta moved(const Vec3<T>& by) const;
};

template <typename T>
T plane_value(const Vec4<T>& plane, const Vec3<T>& x) {
  return glm::dot(Vec3<T>(plane), x) + plane.w;
}

// The plane moved by `by`: x + by is on it where x was.
template <typename T>
Vec4<T> moved_plane(const Vec4<T>& plane, const Vec3<T>& by) {
  return {Vec3<T>(plane), plane.w - glm::dot(Vec3<T>(plane), by)};
}

template <typename T>
GraphFrusta<T> GraphFrusta<T>::moved(const Vec3<T>& by) const {
  GraphFrusta out = *this;
  out.root_eye += by;
  for (GraphNode<T>& n : out.nodes) {
    n.eye += by;
    n.entry = moved_plane(n.entry, by);
    n.exit_plane = moved_plane(n.exit_plane, by);
  }
  for (GraphPiece<T>& p : out.pieces) {
    for (Vec4<T>& row : p.rows) row = moved_plane(row, by);
    for (Vec4<T>& clip : p.clips) clip = moved_plane(clip, by);
  }
  return out;
}

template <typename T>
template <typename U>
GraphFrusta<U> GraphFrusta<T>::cast() const {
  GraphFrusta<U> out;
  out.root_eye = Vec3<U>(root_eye);
  out.root_forward = Vec3<U>(root_forward);
  out.near = U(near);
  out.far = U(far);
  out.width = width;
  out.height = height;
  out.guard_px = U(guard_px);
  for (const GraphNode<T>& n : nodes)
    out.nodes.push_back({Vec3<U>(n.eye), n.has_entry, Vec4<U>(n.entry), n.exit, n.child,
                         Vec4<U>(n.exit_plane), Vec4<U>(n.seam)});
  for (const GraphPiece<T>& p : pieces) {
    GraphPiece<U> q;
    q.node = p.node;
    for (int i = 0; i < 3; ++i) q.rows[size_t(i)] = Vec4<U>(p.rows[size_t(i)]);
    q.clip_count = p.clip_count;
    for (int i = 0; i < p.clip_count; ++i) q.clips[size_t(i)] = Vec4<U>(p.clips[size_t(i)]);
    q.chain_count = p.chain_count;
    q.chain = p.chain;
    out.pieces.push_back(q);
  }
  return out;
}

}  // namespace occam
