#include "cameras/registry.h"

#include <fmt/format.h>

#include "cameras/graph/graph.h"
#include "cameras/orthographic/orthographic.h"
#include "cameras/pinhole/pinhole.h"
#include "cameras/spoc/spoc.h"
#include "cameras/view_frame.h"
#include "util/suggest.h"

namespace occam {

namespace {

// The keys the frame gives values of its own (impostor/placement.cpp sets them on every camera
// whose table has them), and those placement reads (placement_specs): a camera may declare one
// only as the shared spec, with its meaning.
void check_reserved_parameters(const CameraEntry& entry) {
  std::vector<ParamSpec> reserved = view_frame_specs();
  for (ParamSpec& s : image_specs(1.0, 0.0, false)) reserved.push_back(std::move(s));
  for (ParamSpec& s : placement_specs()) reserved.push_back(std::move(s));
  for (const ParamSpec& own : entry.parameters().specs())
    for (const ParamSpec& frame : reserved)
      if (own.name == frame.name && (own.type != frame.type || own.doc != frame.doc))
        throw Error(fmt::format(
            "camera '{}': parameter '{}' is a name the frame reserves ({}: placement sets or reads "
            "it); expected another name, or the shared spec of cameras/view_frame.h or "
            "camera_hooks.h",
            entry.name, own.name, frame.doc));
}

struct Registry {
  std::vector<CameraEntry> cameras;
  size_t listed = 0;  // the first `listed` are the list below; register_camera appends after them
};

Registry& registry() {
  static Registry r = [] {
    Registry list;
    // One entry a line, so adding a camera touches one line (clang-format would pack them).
    // clang-format off
    list.cameras = {
        camera_entry<PinholeCamera>(),
        camera_entry<OrthographicCamera>(),
        camera_entry<SpocCamera>(),
        camera_entry<GraphCamera>(),
    };
    // clang-format on
    for (const CameraEntry& e : list.cameras) check_reserved_parameters(e);
    list.listed = list.cameras.size();
    return list;
  }();
  return r;
}

std::vector<CameraEntry>& registered_cameras() {
  return registry().cameras;
}

}  // namespace

const std::vector<CameraEntry>& camera_registry() {
  return registered_cameras();
}

void register_camera(CameraEntry entry) {
  for (const CameraEntry& e : registered_cameras())
    if (e.name == entry.name)
      throw Error(
          fmt::format("register_camera: a camera named '{}' is already registered; "
                      "expected a new name",
                      entry.name));
  check_reserved_parameters(entry);
  registered_cameras().push_back(std::move(entry));
}

void unregister_camera(std::string_view name) {
  std::vector<CameraEntry>& cameras = registered_cameras();
  for (size_t i = registry().listed; i < cameras.size(); ++i)
    if (cameras[i].name == name) {
      cameras.erase(cameras.begin() + std::ptrdiff_t(i));
      return;
    }
  throw Error(
      fmt::format("unregister_camera: no camera named '{}' was added by register_camera", name));
}

std::vector<std::string> camera_names() {
  std::vector<std::string> names;
  for (const CameraEntry& e : camera_registry()) names.emplace_back(e.name);
  return names;
}

const CameraEntry& find_camera(std::string_view name, const SourceLocation& where) {
  for (const CameraEntry& e : camera_registry())
    if (e.name == name) return e;
  const std::vector<std::string> names = camera_names();
  throw Error(where, fmt::format("unknown camera '{}'{}; expected one of: {}", name,
                                 did_you_mean(std::string(name), names), join(names, ", ")));
}

}  // namespace occam
