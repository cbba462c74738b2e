#pragma once
// Builds a graph camera's frusta from its root pinhole and operations, in double, and rejects
// graphs that cannot be a camera: a bend or merge plane that does not cut every ray of its
// frustum, an eye on the wrong side of its plane, a split plane that leaves its frustum whole,
// a merge of nodes that are not the two branches of one split, frusta that overlap (a point
// with two images), and graphs past the limits the GPU layout has room for.
#include <string>
#include <vector>

#include "cameras/graph/graph_frusta.h"
#include "cameras/graph/graph_ops.h"
#include "cameras/pinhole/pinhole.h"

namespace occam {

// Where operation coordinates live: origin at the anchor, x right, y up and z forward along the
// root camera's axis, lengths in bounding radii. Descriptors then carry across scenes.
struct AnchorFrame {
  glm::dvec3 origin{0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  double unit = 1.0;
  glm::dvec3 point(const glm::dvec3& p) const {
    return origin + unit * (p.x * x + p.y * y + p.z * z);
  }
  glm::dvec3 direction(const glm::dvec3& d) const {
    return glm::normalize(d.x * x + d.y * y + d.z * z);
  }
};

struct FrustumGraph {
  static constexpr int kMaxNodes = device::kGraphMaxNodes, kMaxPieces = device::kGraphMaxPieces;
  GraphFrusta<double> frusta;
  std::vector<std::string> node_names;
  std::vector<std::vector<int>> piece_paths;  // root .. node, per piece

  // Throws a plain message naming the operation at fault; the caller locates it.
  FrustumGraph(const PinholeCamera<double>& root, const std::vector<GraphOp>& ops,
               const AnchorFrame& frame);

  std::string piece_name(size_t piece) const;  // "root>left>left_far"
};

}  // namespace occam
