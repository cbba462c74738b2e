#include "cameras/graph/graph_ops.h"

#include <cctype>
#include <map>

#include <fmt/format.h>

#include "math/vector.h"
#include "params/value_parse.h"
#include "util/error.h"
#include "util/suggest.h"

namespace occam {
namespace {

bool is_name(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

// "[x, y, z]" -> vector, read as parameter values are; throws a message on anything else.
glm::dvec3 parse_vec3(const std::string& key, const std::string& value) {
  const ParamValue parsed = parse_value_text(value);
  const auto* v = std::get_if<glm::dvec3>(&parsed);
  if (!v) throw Error(fmt::format("{}= expects 3 numbers [x, y, z], got '{}'", key, value));
  if (!is_finite(*v)) throw Error(fmt::format("{}= must be finite", key));
  return *v;
}

// Splits "a b key=[1, 2, 3] c" into words, keeping bracketed values whole.
std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (char c : s) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (std::isspace(static_cast<unsigned char>(c)) && depth == 0) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

GraphOp parse_op(const std::string& text) {
  GraphOp op;
  op.text = text;
  const size_t arrow = text.find("->");
  if (arrow == std::string::npos) throw Error("expected '-> NAME' naming what it creates");
  std::vector<std::string> lhs = words(text.substr(0, arrow));
  op.outputs = words(text.substr(arrow + 2));
  if (lhs.empty()) throw Error("expected split, bend or merge");
  const std::string kind = lhs[0];
  size_t inputs = 1, outputs = 1;
  std::vector<std::string> keys;
  if (kind == "split") {
    op.kind = GraphOpKind::kSplit;
    outputs = 2;
    keys = {"normal"};
  } else if (kind == "bend") {
    op.kind = GraphOpKind::kBend;
    keys = {"point", "normal", "eye"};
  } else if (kind == "merge") {
    op.kind = GraphOpKind::kMerge;
    inputs = 2;
    keys = {"point", "normal", "eye"};
  } else {
    throw Error(fmt::format("unknown operation '{}'; expected split, bend or merge", kind));
  }
  std::map<std::string, std::string> values;
  for (size_t i = 1; i < lhs.size(); ++i) {
    const size_t eq = lhs[i].find('=');
    if (eq == std::string::npos) {
      op.inputs.push_back(lhs[i]);
      continue;
    }
    const std::string key = lhs[i].substr(0, eq);
    bool known = false;
    for (const auto& k : keys) known |= k == key;
    if (!known)
      throw Error(fmt::format("{} takes {}=; unknown key '{}'", kind, join(keys, "=, "), key));
    if (!values.emplace(key, lhs[i].substr(eq + 1)).second)
      throw Error(fmt::format("key '{}' given twice", key));
  }
  if (op.inputs.size() != inputs)
    throw Error(fmt::format("{} takes {} node name{} before its keys, got {}", kind, inputs,
                            inputs > 1 ? "s" : "", op.inputs.size()));
  if (op.outputs.size() != outputs)
    throw Error(fmt::format("{} creates {} node{} after '->', got {}", kind, outputs,
                            outputs > 1 ? "s" : "", op.outputs.size()));
  for (const auto& n : op.inputs)
    if (!is_name(n)) throw Error(fmt::format("'{}' is not a node name", n));
  for (const auto& n : op.outputs)
    if (!is_name(n)) throw Error(fmt::format("'{}' is not a node name", n));
  for (const auto& k : keys) {
    const auto it = values.find(k);
    if (it == values.end()) throw Error(fmt::format("{} needs {}=[x, y, z]", kind, k));
    const glm::dvec3 v = parse_vec3(k, it->second);
    if (k == "point") op.point = v;
    if (k == "eye") op.eye = v;
    if (k == "normal") {
      if (glm::length(v) < 1e-12) throw Error("normal= must not be zero");
      op.normal = glm::normalize(v);
    }
  }
  return op;
}

}  // namespace

std::vector<GraphOp> parse_graph_ops(const std::string& text) {
  std::vector<GraphOp> ops;
  std::string cur;
  auto flush = [&] {
    const std::string t = trim(cur);
    cur.clear();
    if (t.empty() || t[0] == '#') return;
    try {
      ops.push_back(parse_op(t));
    } catch (const Error& e) {
      throw Error(fmt::format("operation {} ('{}'): {}", ops.size() + 1, t, e.what()));
    }
  };
  for (char c : text) {
    if (c == '\n' || c == ';') {
      flush();
    } else {
      cur += c;
    }
  }
  flush();
  return ops;
}

}  // namespace occam
