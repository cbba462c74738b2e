#include "experiment/spec/frame_sections.h"

#include <cmath>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "params/value_parse.h"
#include "util/suggest.h"

namespace occam {

std::vector<glm::dvec3> parse_eye_positions(const std::string& text, const SourceLocation& where) {
  std::vector<glm::dvec3> eyes;
  size_t at = 0;
  const auto fail = [&](const std::string& why) {
    throw Error(where, fmt::format("key 'positions' of [scene.eye_path] = {}: {}; expected "
                                   "\"[x, y, z], [x, y, z], ...\" with at least one eye",
                                   quoted(text), why));
  };
  while (true) {
    at = text.find_first_not_of(" \t\n,;", at);
    if (at == std::string::npos) break;
    if (text[at] != '[') fail(fmt::format("unexpected '{}' at character {}", text[at], at + 1));
    const size_t close = text.find(']', at);
    if (close == std::string::npos) fail("a '[' without its ']'");
    const ParamValue v = parse_value_text(text.substr(at, close - at + 1));
    const auto* eye = std::get_if<glm::dvec3>(&v);
    if (!eye) fail(fmt::format("eye {} is not 3 numbers", eyes.size() + 1));
    if (!std::isfinite(eye->x) || !std::isfinite(eye->y) || !std::isfinite(eye->z))
      fail(fmt::format("eye {} is not finite", eyes.size() + 1));
    eyes.push_back(*eye);
    at = close + 1;
  }
  if (eyes.empty()) fail("no eye");
  constexpr size_t kMaxEyes = 1024;  // as many as `frames` allows
  if (eyes.size() > kMaxEyes) fail(fmt::format("{} eyes, over {}", eyes.size(), kMaxEyes));
  return eyes;
}

std::string eye_positions_text(const toml::node& node, const std::string& file) {
  const toml::array* list = node.as_array();
  if (!list || list->empty())
    throw Error(location_of(node, file),
                "key 'positions' of [scene.eye_path]: expected an array of [x, y, z] eyes, for "
                "example [[0.8, 1.5, 2.0], [1.2, 1.5, 1.8]]");
  std::vector<std::string> eyes;
  for (const toml::node& e : *list) {
    const toml::array* xyz = e.as_array();
    const ParamValue v = xyz && xyz->size() == 3
                             ? value_from_toml(e, file, "scene.eye_path.positions")
                             : ParamValue(false);
    if (!std::holds_alternative<glm::dvec3>(v))
      throw Error(location_of(e, file),
                  "key 'positions' of [scene.eye_path]: each eye must be an array of 3 numbers");
    eyes.push_back(to_string(v));
  }
  return join(eyes, ", ");
}

}  // namespace occam
