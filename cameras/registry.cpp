#include "cameras/registry.h"

#include <fmt/format.h>

#include "cameras/graph/graph.h"
#include "cameras/orthographic/orthographic.h"
#include "cameras/pinhole/pinhole.h"
#include "cameras/spoc/spoc.h"
#include "util/suggest.h"

namespace occam {

const std::vector<CameraEntry>& camera_registry() {
  static const std::vector<CameraEntry> cameras = {
      camera_entry<PinholeCamera>(),
      camera_entry<OrthographicCamera>(),
      camera_entry<SpocCamera>(),
      camera_entry<GraphCamera>(),
  };
  return cameras;
}

const CameraEntry& find_camera(std::string_view name, const SourceLocation& where) {
  std::vector<std::string> names;
  for (const CameraEntry& e : camera_registry()) {
    if (e.name == name) return e;
    names.emplace_back(e.name);
  }
  throw Error(where, fmt::format("unknown camera '{}'{}; expected one of: {}", name,
                                 did_you_mean(std::string(name), names), join(names, ", ")));
}

}  // namespace occam
