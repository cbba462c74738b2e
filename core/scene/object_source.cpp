#include "scene/object_source.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "scene/mesh_import.h"
#include "scene/procedural.h"
#include "scene/scene.h"
#include "util/suggest.h"

namespace occam {
namespace {

constexpr std::string_view kProcedural = "procedural:";

TriangleMesh procedural_object(const std::string& name, const SourceLocation& where) {
  if (name == "sphere") return make_sphere(1.0, 96, 48);
  if (name == "cube") return make_box(glm::dvec3(1.0 / std::sqrt(3.0)), 16);  // corners at 1
  if (name == "bumpy_sphere") return make_bumpy_sphere(20000, 0.9, 0.1);
  if (name == "torus") {  // axis along x: the impostor camera on +x looks through the hole
    TriangleMesh t = make_torus(0.7, 0.3, 128, 48);
    t.transform(make_transform({0, 0, 0}, {0, 0, 1}, 90.0, 1.0));
    return t;
  }
  if (name == "two_spheres") {  // the front one (toward +x) hides part of the back one
    TriangleMesh back = make_sphere(0.6, 96, 48), front = make_sphere(0.45, 96, 48);
    back.transform(make_transform({-0.35, 0, 0}, {0, 1, 0}, 0, 1));
    front.transform(make_transform({0.4, 0.15, 0.05}, {0, 1, 0}, 0, 1));
    TriangleMesh both = merge({back, front});
    both.name = "two_spheres";
    return both;
  }
  if (name == "pillar_room") {  // a wall across -x with a square pillar in front of it (+x)
    TriangleMesh wall = make_box({0.04, 0.6, 0.6}, 24), pillar = make_box({0.12, 0.6, 0.12}, 24);
    wall.transform(make_transform({-0.5, 0, 0}, {0, 1, 0}, 0, 1));
    pillar.transform(make_transform({0.3, 0, 0}, {0, 1, 0}, 0, 1));
    TriangleMesh room = merge({wall, pillar});
    room.name = "pillar_room";
    return room;
  }
  throw Error(where, fmt::format("unknown procedural object '{}'{}; expected one of: {}", name,
                                 did_you_mean(name, procedural_object_names()),
                                 join(procedural_object_names(), ", ")));
}

}  // namespace

const std::vector<std::string>& procedural_object_names() {
  static const std::vector<std::string> names = {"sphere", "cube",        "bumpy_sphere",
                                                 "torus",  "two_spheres", "pillar_room"};
  return names;
}

void check_object(const std::string& object, const SourceLocation& where) {
  if (object.rfind(kProcedural, 0) == 0) {
    const std::string name = object.substr(kProcedural.size());
    const auto& names = procedural_object_names();
    if (std::find(names.begin(), names.end(), name) == names.end()) procedural_object(name, where);
    return;
  }
  std::error_code ec;
  const auto path = resolve_mesh_path(object);
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(where, fmt::format("key 'scene.object': {}: mesh file not found (expected an OBJ, "
                                   "PLY, glTF or other assimp format, or procedural:<name>)",
                                   quoted(path.string())));
}

TriangleMesh load_object(const std::string& object, const SourceLocation& where,
                         std::vector<std::string>* warnings) {
  if (object.rfind(kProcedural, 0) == 0)
    return procedural_object(object.substr(kProcedural.size()), where);
  try {
    return load_mesh(object, {.normalize_to_unit_sphere = true}, warnings);
  } catch (const Error& e) {
    throw Error(where, fmt::format("key 'scene.object': {}", e.what()));  // the file's own error
  }
}

}  // namespace occam
