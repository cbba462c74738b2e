#include "experiment/plan/canonical.h"

#include <algorithm>

#include <fmt/format.h>

#include "experiment/plan/plan.h"

namespace occam {

std::string canonical_of(const std::map<std::string, ParamValue>& params, const std::string& prefix,
                         const std::vector<std::string>& except) {
  std::string s = "{";
  for (const auto& [key, v] : params) {
    const std::string& k = key;  // clang 15 cannot capture a structured binding (P1091)
    if (!prefix.empty() && k.rfind(prefix, 0) != 0) continue;
    if (std::any_of(except.begin(), except.end(),
                    [&](const std::string& e) { return k.rfind(e, 0) == 0; }))
      continue;
    if (s.size() > 1) s += ",";
    s += "\"" + k + "\":" + value_json(v);
  }
  return s + "}";
}

std::string pose_json(const glm::dmat4& m) {
  std::string s = "[";
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) s += fmt::format("{}{:.17g}", c + r ? "," : "", m[c][r]);
  return s + "]";
}

}  // namespace occam
