#include "scene/object_source.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "scene/analytic_primitive.h"
#include "scene/mesh_import.h"
#include "scene/procedural.h"
#include "scene/scene.h"
#include "util/suggest.h"

namespace occam {
namespace {

constexpr std::string_view kProcedural = "procedural:";

// None for shapes with no closed form (bumpy_sphere).
std::optional<std::vector<ProceduralPart>> procedural_parts(const std::string& name) {
  using Kind = AnalyticPrimitive::Kind;
  const glm::dmat4 identity(1.0);
  const auto at = [](const glm::dvec3& translate) {
    return make_transform(translate, {0, 1, 0}, 0, 1);
  };
  if (name == "sphere") return {{{{Kind::kSphere, glm::dvec3(1.0), identity}, 48}}};
  if (name == "cube")  // corners on the unit sphere
    return {{{{Kind::kBox, glm::dvec3(1.0 / std::sqrt(3.0)), identity}, 16}}};
  if (name == "torus")  // axis along x: the impostor camera on +x looks through the hole
    return {
        {{{Kind::kTorus, {0.7, 0.3, 0.0}, make_transform({0, 0, 0}, {0, 0, 1}, 90.0, 1.0)}, 48}}};
  if (name == "two_spheres")  // the front one (toward +x) hides part of the back one
    return {{{{Kind::kSphere, glm::dvec3(0.6), at({-0.35, 0, 0})}, 48},
             {{Kind::kSphere, glm::dvec3(0.45), at({0.4, 0.15, 0.05})}, 48}}};
  if (name == "pillar_room")  // a wall across -x with a square pillar in front of it (+x)
    return {{{{Kind::kBox, {0.04, 0.6, 0.6}, at({-0.5, 0, 0})}, 24},
             {{Kind::kBox, {0.12, 0.6, 0.12}, at({0.3, 0, 0})}, 24}}};
  return std::nullopt;
}

TriangleMesh procedural_object(const std::string& name, const SourceLocation& where) {
  if (name == "bumpy_sphere") return make_bumpy_sphere(20000, 0.9, 0.1);
  const auto parts = procedural_parts(name);
  if (!parts)
    throw Error(where, fmt::format("unknown procedural object '{}'{}; expected one of: {}", name,
                                   did_you_mean(name, procedural_object_names()),
                                   join(procedural_object_names(), ", ")));
  if (parts->size() == 1) return tessellate(parts->front().shape, parts->front().level);
  std::vector<TriangleMesh> meshes;
  for (const ProceduralPart& part : *parts) meshes.push_back(tessellate(part.shape, part.level));
  TriangleMesh all = merge(meshes);
  all.name = name;
  return all;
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

std::optional<std::vector<ProceduralPart>> analytic_object(const std::string& object) {
  if (object.rfind(kProcedural, 0) != 0) return std::nullopt;
  return procedural_parts(object.substr(kProcedural.size()));
}

std::vector<std::string> analytic_object_names() {
  std::vector<std::string> names;
  for (const std::string& name : procedural_object_names())
    if (procedural_parts(name)) names.push_back(name);
  return names;
}

std::vector<AnalyticPrimitive> analytic_shapes(const std::string& object) {
  std::vector<AnalyticPrimitive> shapes;
  if (const auto parts = analytic_object(object))
    for (const ProceduralPart& part : *parts) shapes.push_back(part.shape);
  return shapes;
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
