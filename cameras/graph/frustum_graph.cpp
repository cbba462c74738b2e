#include "cameras/graph/frustum_graph.h"

#include <algorithm>
#include <functional>

#include <fmt/format.h>

#include "cameras/graph/graph_math.h"
#include "math/halfspaces.h"
#include "util/suggest.h"

namespace occam {
namespace {

using Plane = glm::dvec4;

// The central projection from `eye` onto `plane` (points beyond it go to their shadow on it), as
// a 4x4 matrix on homogeneous points: a homography, so chains of them stay projective.
glm::dmat4 central_projection(const glm::dvec3& eye, const Plane& plane) {
  const glm::dvec3 n(plane);
  const double c = -plane.w, ne = glm::dot(n, eye);
  glm::dmat4 h(0.0);
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) h[col][row] = eye[row] * n[col] + (row == col ? c - ne : 0.0);
    h[3][row] = -c * eye[row];
  }
  for (int col = 0; col < 3; ++col) h[col][3] = n[col];
  h[3][3] = -ne;
  return h;
}

Plane normalized(const Plane& p) {
  return p / std::max(1e-300, glm::length(glm::dvec3(p)));
}

// Where `side` changes sign on the segment from a to b (it does at one end and not the other).
template <typename Side>
glm::dvec2 crossing(const Side& side, const glm::dvec2& a, const glm::dvec2& b) {
  const bool at_a = side(a) >= 0;
  double lo = 0, hi = 1;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    ((side(a + mid * (b - a)) >= 0) == at_a ? lo : hi) = mid;
  }
  return a + 0.5 * (lo + hi) * (b - a);
}

struct Builder {
  const PinholeCamera<double>& root;
  const AnchorFrame& frame;
  FrustumGraph& out;
  std::vector<int> branch_split, branch_side;  // the innermost split branch each node is on

  GraphFrusta<double>& g() { return out.frusta; }

  int find(const std::string& name) const {
    for (size_t i = 0; i < out.node_names.size(); ++i)
      if (out.node_names[i] == name) return int(i);
    throw Error(fmt::format("unknown node '{}'{}; nodes so far: {}", name,
                            did_you_mean(name, out.node_names), join(out.node_names, ", ")));
  }

  int leaf(const std::string& name) {
    const int i = find(name);
    if (g().nodes[size_t(i)].exit != GraphExit::kNone)
      throw Error(fmt::format("node '{}' already ends in an earlier split, bend or merge", name));
    return i;
  }

  int add_node(const std::string& name, const GraphNode<double>& node, int split, int side) {
    for (const auto& n : out.node_names)
      if (n == name) throw Error(fmt::format("node name '{}' is taken", name));
    if (int(g().nodes.size()) >= FrustumGraph::kMaxNodes)
      throw Error(fmt::format("a graph camera has at most {} nodes", FrustumGraph::kMaxNodes));
    out.node_names.push_back(name);
    g().nodes.push_back(node);
    branch_split.push_back(split);
    branch_side.push_back(side);
    return int(g().nodes.size()) - 1;
  }

  // Root first; every path to `node` (two through each merge above it).
  std::vector<std::vector<int>> paths_to(int node) const {
    std::vector<std::vector<int>> found;
    std::vector<int> path;
    std::function<void(int)> visit = [&](int i) {
      path.push_back(i);
      const GraphNode<double>& n = out.frusta.nodes[size_t(i)];
      if (i == node)
        found.push_back(path);
      else if (n.exit == GraphExit::kSplit) {
        visit(n.child[0]);
        visit(n.child[1]);
      } else if (n.exit == GraphExit::kContinue) {
        visit(n.child[0]);
      }
      path.pop_back();
    };
    visit(0);
    return found;
  }

  // The pixel's straight piece inside the last node of `path`.
  RaySegment<double> segment_in(const glm::dvec2& pixel, const std::vector<int>& path) const {
    auto math = make_graph_math(out.frusta, root);
    const PixelRay<double> r = walk_graph_ray(math, pixel, root.ray(pixel).segments[0], &path);
    return r.segments[size_t(r.segment_count - 1)];
  }

  // The corners of the part of the (guarded) image whose rays reach the last node of `path`:
  // the image rectangle cut by each split on the way.
  std::vector<glm::dvec2> image_region(const std::vector<int>& path) const {
    const double g = out.frusta.guard_px, w = out.frusta.width, h = out.frusta.height;
    std::vector<glm::dvec2> poly = {{-g, -g}, {w + g, -g}, {w + g, h + g}, {-g, h + g}};
    for (size_t k = 1; k < path.size(); ++k) {
      const GraphNode<double>& parent = out.frusta.nodes[size_t(path[k - 1])];
      if (parent.exit != GraphExit::kSplit) continue;
      const double sign = path[k] == parent.child[0] ? 1.0 : -1.0;
      const std::vector<int> prefix(path.begin(), path.begin() + long(k));
      const auto side = [&](const glm::dvec2& px) {
        return sign * glm::dot(glm::dvec3(parent.exit_plane), segment_in(px, prefix).per_depth);
      };
      std::vector<glm::dvec2> next;
      for (size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        const double sa = side(a), sb = side(b);
        if (sa >= 0) next.push_back(a);
        if ((sa >= 0) != (sb >= 0)) next.push_back(crossing(side, a, b));  // the split's line
      }
      poly = next;
    }
    return poly;
  }

  // The line in the image where the leg in the last node of `path` turns from one side of a
  // split plane through the node's eye (normal m) to the other: a line, since the leg is a
  // projective function of the pixel, through the two points where it crosses the region's
  // edges. As GraphNode::seam, oriented toward child 0; 0 where the split leaves the region
  // whole.
  glm::dvec4 seam_line(const std::vector<int>& path, const glm::dvec3& m) const {
    const auto side = [&](const glm::dvec2& px) {
      return glm::dot(m, segment_in(px, path).per_depth);
    };
    const std::vector<glm::dvec2> poly = image_region(path);
    std::vector<glm::dvec2> on_line;
    glm::dvec2 clearest = poly.front();
    for (size_t i = 0; i < poly.size(); ++i) {
      const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
      if (std::abs(side(a)) > std::abs(side(clearest))) clearest = a;
      if ((side(a) >= 0) != (side(b) >= 0)) on_line.push_back(crossing(side, a, b));
    }
    if (on_line.size() < 2) return glm::dvec4(0.0);
    const glm::dvec2 along = glm::normalize(on_line.back() - on_line.front());
    glm::dvec2 normal(-along.y, along.x);
    if ((glm::dot(normal, clearest - on_line.front()) >= 0) != (side(clearest) >= 0))
      normal = -normal;
    return {normal, 0.5 * (on_line.front() + on_line.back())};
  }

  // A bend or merge plane must cross every ray of the node beyond its entry and before far.
  void check_cuts(int node, const Plane& plane) const {
    for (const auto& path : paths_to(node))
      for (const glm::dvec2& px : image_region(path)) {
        const RaySegment<double> s = segment_in(px, path);
        const double rate = glm::dot(glm::dvec3(plane), s.per_depth);
        const std::string where =
            fmt::format("the ray through pixel ({:.1f}, {:.1f}) of frustum '{}'", px.x, px.y,
                        out.node_names[size_t(node)]);
        if (!(rate > 1e-9 * glm::length(s.per_depth)))
          throw Error(
              fmt::format("the plane does not cut its frustum: {} runs parallel to it or "
                          "away from it",
                          where));
        const double cross = -plane_value(plane, s.origin) / rate;
        if (!(cross > s.depth_begin))
          throw Error(
              fmt::format("the plane does not cut its frustum: {} meets it before the "
                          "frustum begins (depth {:.4g} < {:.4g})",
                          where, cross, s.depth_begin));
        if (!(cross < out.frusta.far))
          throw Error(
              fmt::format("the plane does not cut its frustum: {} meets it beyond far "
                          "(depth {:.4g} > {:.4g})",
                          where, cross, out.frusta.far));
      }
  }

  static void check_eye(const glm::dvec3& eye, const Plane& plane, double unit) {
    const double d = plane_value(plane, eye);
    if (!(d < -1e-9 * unit))
      throw Error(
          fmt::format("the new eye must lie before its plane, on the side the rays come "
                      "from; it is {:.4g} bounding radii beyond it",
                      d / unit));
  }

  Plane plane_of(const GraphOp& op) const {
    const glm::dvec3 n = frame.direction(op.normal);
    return {n, -glm::dot(n, frame.point(op.point))};
  }

  void apply(const GraphOp& op) {
    if (op.kind == GraphOpKind::kSplit) {
      const int parent = leaf(op.inputs[0]);
      const glm::dvec3 eye = g().nodes[size_t(parent)].eye;
      const glm::dvec3 m = frame.direction(op.normal);
      const Plane plane{m, -glm::dot(m, eye)};
      for (const auto& path : paths_to(parent)) {
        bool positive = false, negative = false;
        for (const glm::dvec2& px : image_region(path)) {
          const glm::dvec3 d = glm::normalize(segment_in(px, path).per_depth);
          positive |= glm::dot(m, d) > 1e-6;
          negative |= glm::dot(m, d) < -1e-6;
        }
        if (!(positive && negative))
          throw Error(
              fmt::format("the split plane does not divide frustum '{}': all of it lies on "
                          "one side",
                          op.inputs[0]));
      }
      GraphNode<double> child;
      child.eye = eye;
      const int a = add_node(op.outputs[0], child, parent, 0);
      const int b = add_node(op.outputs[1], child, parent, 1);
      GraphNode<double>& p = g().nodes[size_t(parent)];
      p.exit = GraphExit::kSplit;
      p.child = {a, b};
      p.exit_plane = plane;
      // Below a merge two paths reach the node, each with its own line: none is kept.
      const auto paths = paths_to(parent);
      if (paths.size() == 1) p.seam = seam_line(paths.front(), m);
      return;
    }
    std::vector<int> parents;
    for (const auto& name : op.inputs) parents.push_back(leaf(name));
    int split = branch_split[size_t(parents[0])], side = branch_side[size_t(parents[0])];
    if (op.kind == GraphOpKind::kMerge) {
      const int a = parents[0], b = parents[1];
      if (a == b) throw Error("merge needs two different nodes");
      if (branch_split[size_t(a)] < 0 || branch_split[size_t(a)] != branch_split[size_t(b)] ||
          branch_side[size_t(a)] == branch_side[size_t(b)])
        throw Error(
            fmt::format("'{}' and '{}' are not siblings: a merge joins the two branches of "
                        "one split",
                        op.inputs[0], op.inputs[1]));
      split = branch_split[size_t(branch_split[size_t(a)])];
      side = branch_side[size_t(branch_split[size_t(a)])];
    }
    const Plane plane = plane_of(op);
    const glm::dvec3 eye = frame.point(op.eye);
    check_eye(eye, plane, frame.unit);
    for (int p : parents) check_cuts(p, plane);
    GraphNode<double> child;
    child.eye = eye;
    child.has_entry = true;
    child.entry = plane;
    const int c = add_node(op.outputs[0], child, split, side);
    for (int p : parents) {
      GraphNode<double>& n = g().nodes[size_t(p)];
      n.exit = GraphExit::kContinue;
      n.child = {c, -1};
      n.exit_plane = plane;
    }
  }

  GraphPiece<double> piece_of(const std::vector<int>& path) const {
    const auto& nodes = out.frusta.nodes;
    GraphPiece<double> piece;
    piece.node = path.back();
    std::vector<Plane> clips;
    glm::dmat4 to_node(1.0);  // piece space -> the current node's space
    const auto pull = [&](const Plane& p) { return normalized(glm::transpose(to_node) * p); };
    const GraphNode<double>& last = nodes[size_t(path.back())];
    if (last.exit == GraphExit::kContinue) clips.push_back(pull(-last.exit_plane));
    for (size_t k = path.size(); k-- > 0;) {
      const GraphNode<double>& n = nodes[size_t(path[k])];
      if (k > 0 && nodes[size_t(path[k - 1])].exit == GraphExit::kSplit) {
        const GraphNode<double>& parent = nodes[size_t(path[k - 1])];
        clips.push_back(pull(path[k] == parent.child[0] ? parent.exit_plane : -parent.exit_plane));
      }
      if (n.has_entry) {
        clips.push_back(pull(n.entry));
        if (piece.chain_count >= GraphPiece<double>::kMaxChain)
          throw Error(
              fmt::format("a path crosses at most {} planes", GraphPiece<double>::kMaxChain));
        piece.chain[size_t(piece.chain_count++)] = path[k];
        to_node = central_projection(n.eye, n.entry) * to_node;
      }
    }
    const glm::dvec3 f = root.frame().forward, c0 = root.frame().eye;
    clips.push_back(pull({f, -glm::dot(f, c0) - root.near_depth()}));
    if (clips.size() > size_t(GraphPiece<double>::kMaxClips))
      throw Error(fmt::format("frustum '{}' needs {} bounding planes; at most {}",
                              out.node_names[size_t(piece.node)], clips.size(),
                              GraphPiece<double>::kMaxClips));
    for (size_t i = 0; i < clips.size(); ++i) piece.clips[i] = clips[i];
    piece.clip_count = int(clips.size());
    const glm::dvec3 r = root.fx() * root.frame().right + root.cx() * f;
    const glm::dvec3 d = root.fy() * root.frame().down + root.cy() * f;
    const std::array<Plane, 3> image = {Plane{r, -glm::dot(r, c0)}, Plane{d, -glm::dot(d, c0)},
                                        Plane{f, -glm::dot(f, c0)}};
    double largest = 0;
    for (int i = 0; i < 3; ++i) {
      piece.rows[size_t(i)] = glm::transpose(to_node) * image[size_t(i)];
      for (int j = 0; j < 4; ++j) largest = std::max(largest, std::abs(piece.rows[size_t(i)][j]));
    }
    for (auto& row : piece.rows) row /= largest;  // scale-free, kind to float
    return piece;
  }

  // Every half-space bounding piece i (the camera's own, graph_bound), within a box past far.
  std::vector<Plane> bounds_of(device_math::GraphMath<double>& math, int i) const {
    std::vector<Plane> b;
    for (int k = 0; k < math.graph_bound_count(i); ++k) b.push_back(math.graph_bound(i, k));
    const glm::dvec3 c0 = out.frusta.root_eye;
    const double box = box_size();
    for (int axis = 0; axis < 3; ++axis) {
      glm::dvec3 e(0.0);
      e[axis] = 1.0;
      b.push_back({e, box - glm::dot(e, c0)});
      b.push_back({-e, box + glm::dot(e, c0)});
    }
    return b;
  }

  double box_size() const {
    return 2.0 * out.frusta.far * glm::length(root.ray({0, 0}).segments[0].per_depth);
  }

  void rebuild_pieces() {
    out.frusta.pieces.clear();
    out.piece_paths.clear();
    std::vector<int> path;
    std::function<void(int)> visit = [&](int i) {
      path.push_back(i);
      const GraphNode<double>& n = out.frusta.nodes[size_t(i)];
      if (n.exit == GraphExit::kSplit) {
        visit(n.child[0]);
        visit(n.child[1]);
      } else {
        out.piece_paths.push_back(path);
        out.frusta.pieces.push_back(piece_of(path));
        if (n.exit == GraphExit::kContinue) visit(n.child[0]);
      }
      path.pop_back();
    };
    visit(0);
    if (out.frusta.pieces.size() > size_t(FrustumGraph::kMaxPieces))
      throw Error(fmt::format("the graph has {} frusta; at most {}", out.frusta.pieces.size(),
                              FrustumGraph::kMaxPieces));
  }

  void check_overlaps() const {
    const auto& pieces = out.frusta.pieces;
    const double box = box_size();
    auto math = make_graph_math(out.frusta, root);
    for (size_t i = 0; i < pieces.size(); ++i)
      for (size_t j = i + 1; j < pieces.size(); ++j) {
        const auto a = bounds_of(math, int(i)), b = bounds_of(math, int(j));
        const auto x = common_interior_point(a, b, box, 1e-7 * box);
        if (!x) continue;
        const glm::dvec3 local =
            (*x - frame.origin) / frame.unit;  // in the anchor frame, for the message
        const glm::dvec3 v(glm::dot(local, frame.x), glm::dot(local, frame.y),
                           glm::dot(local, frame.z));
        throw Error(
            fmt::format("frusta '{}' and '{}' overlap, for instance at [{:.3g}, {:.3g}, "
                        "{:.3g}]: a point there would have two images",
                        out.piece_name(i), out.piece_name(j), v.x, v.y, v.z));
      }
  }
};

}  // namespace

FrustumGraph::FrustumGraph(const PinholeCamera<double>& root, const std::vector<GraphOp>& ops,
                           const AnchorFrame& frame) {
  frusta.root_eye = root.frame().eye;
  frusta.root_forward = root.frame().forward;
  frusta.near = root.near_depth();
  frusta.far = root.far_depth();
  frusta.width = root.width();
  frusta.height = root.height();
  Builder b{root, frame, *this, {}, {}};
  GraphNode<double> origin;
  origin.eye = root.frame().eye;
  b.add_node("root", origin, -1, -1);
  b.rebuild_pieces();
  for (size_t i = 0; i < ops.size(); ++i) {
    try {
      b.apply(ops[i]);
      b.rebuild_pieces();
    } catch (const Error& e) {
      throw Error(fmt::format("operation {} ('{}'): {}", i + 1, ops[i].text, e.what()));
    }
  }
  // On the finished graph: a frustum may cross one that a later operation bends away.
  b.check_overlaps();
}

std::string FrustumGraph::piece_name(size_t piece) const {
  std::vector<std::string> names;
  for (int n : piece_paths[piece]) names.push_back(node_names[size_t(n)]);
  return join(names, ">");
}

}  // namespace occam
