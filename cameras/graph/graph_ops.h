#pragma once
// The operations that grow a graph camera from its root pinhole, as a descriptor writes them:
// one per line (or separated by ';'):
//
//   split NODE normal=[x, y, z] -> A B
//   bend  NODE point=[x, y, z] normal=[x, y, z] eye=[x, y, z] -> NEW
//   merge A B  point=[x, y, z] normal=[x, y, z] eye=[x, y, z] -> NEW
//
// The root frustum is called "root". Coordinates are in the anchor frame (see graph.h): x right,
// y up, z forward along the root camera's axis, origin at the anchor, unit = bounding radius.
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace occam {

enum class GraphOpKind { kSplit, kBend, kMerge };

struct GraphOp {
  GraphOpKind kind;
  std::vector<std::string> inputs;   // the node(s) the operation ends
  std::vector<std::string> outputs;  // the node(s) it creates
  glm::dvec3 point{0}, normal{0}, eye{0};
  std::string text;  // the operation as written, for messages
};

// Parses the text; a malformed operation throws a plain message ("operation 2 ('bend x'): ...")
// that the caller places at the descriptor key.
std::vector<GraphOp> parse_graph_ops(const std::string& text);

}  // namespace occam
