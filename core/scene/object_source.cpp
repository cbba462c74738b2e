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

// Local y (the torus's axis as tessellated) turned onto -axis; a torus is the same either way,
// and the default axis +x gives the quarter turn about z the torus has always had.
glm::dmat4 torus_rotation(const glm::dvec3& axis) {
  const glm::dvec3 to = -glm::normalize(axis), y(0, 1, 0);
  const glm::dvec3 about = glm::cross(y, to);
  const double c = std::clamp(glm::dot(y, to), -1.0, 1.0);
  if (glm::length(about) < 1e-12)
    return c > 0 ? glm::dmat4(1.0) : make_transform({}, {1, 0, 0}, 180, 1);
  return make_transform({}, about, glm::degrees(std::acos(c)), 1);
}

void check_half_extents(const ShapeParams& shape, const std::string& key) {
  const glm::dvec3 h = shape.vec3(key);
  if (!(h.x > 0 && h.y > 0 && h.z > 0))
    shape.fail(key, "a box needs a positive size along every axis", "three positive numbers");
}

// None for shapes with no closed form (bumpy_sphere). Sizes from `shape` ([shape] keys).
std::optional<std::vector<ProceduralPart>> procedural_parts(const std::string& name,
                                                            const ShapeParams& shape) {
  using Kind = AnalyticPrimitive::Kind;
  const glm::dmat4 identity(1.0);
  const auto at = [](const glm::dvec3& translate) {
    return make_transform(translate, {0, 1, 0}, 0, 1);
  };
  const int64_t level = shape.integer("level");
  if (level != 0 && level < 4)
    shape.fail("level", "too coarse to hold the shape", "0 (each shape's own) or 4 and more");
  const auto level_or = [&](int own) { return level == 0 ? own : int(level); };
  if (name == "sphere") return {{{{Kind::kSphere, glm::dvec3(1.0), identity}, level_or(48)}}};
  if (name == "cube") {
    check_half_extents(shape, "box_half_extents");
    return {{{{Kind::kBox, shape.vec3("box_half_extents"), identity}, level_or(16)}}};
  }
  if (name == "torus") {
    const double major = shape.number("torus_major"), minor = shape.number("torus_minor");
    if (!(minor < major))
      shape.fail("torus_minor",
                 fmt::format("not below torus_major = {} (the tube would cross "
                             "the axis)",
                             major),
                 "a radius below torus_major");
    const glm::dvec3 axis = shape.vec3("torus_axis");
    if (!(glm::length(axis) > 0)) shape.fail("torus_axis", "no direction", "a non-zero vector");
    return {{{{Kind::kTorus, {major, minor, 0.0}, torus_rotation(axis)}, level_or(48)}}};
  }
  if (name == "two_spheres")
    return {
        {{{Kind::kSphere, glm::dvec3(shape.number("back_radius")), at(shape.vec3("back_center"))},
          level_or(48)},
         {{Kind::kSphere, glm::dvec3(shape.number("front_radius")), at(shape.vec3("front_center"))},
          level_or(48)}}};
  if (name == "pillar_room") {
    check_half_extents(shape, "wall_half_extents");
    check_half_extents(shape, "pillar_half_extents");
    return {{{{Kind::kBox, shape.vec3("wall_half_extents"), at(shape.vec3("wall_center"))},
              level_or(24)},
             {{Kind::kBox, shape.vec3("pillar_half_extents"), at(shape.vec3("pillar_center"))},
              level_or(24)}}};
  }
  return std::nullopt;
}

TriangleMesh procedural_object(const std::string& name, const SourceLocation& where,
                               const ShapeParams& shape) {
  if (name == "bumpy_sphere") return make_bumpy_sphere(20000, 0.9, 0.1);
  const auto parts = procedural_parts(name, shape);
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

void check_object(const std::string& object, const SourceLocation& where, std::string_view key,
                  std::string_view also_expected) {
  if (object.rfind(kProcedural, 0) == 0) {
    const std::string name = object.substr(kProcedural.size());
    const auto& names = procedural_object_names();
    if (std::find(names.begin(), names.end(), name) == names.end())
      procedural_object(name, where, {});
    return;
  }
  const auto path = resolve_mesh_path(object);
  if (const std::string problem = mesh_path_problem(path); !problem.empty())
    throw Error(where, fmt::format("key '{}': {}: {} (expected {}an OBJ, PLY, glTF or other "
                                   "assimp format, or procedural:<name>)",
                                   key, quoted(path.string()), problem, also_expected));
}

std::optional<std::vector<ProceduralPart>> analytic_object(const std::string& object,
                                                           const ShapeParams& shape) {
  if (object.rfind(kProcedural, 0) != 0) return std::nullopt;
  return procedural_parts(object.substr(kProcedural.size()), shape);
}

std::vector<std::string> analytic_object_names() {
  std::vector<std::string> names;
  for (const std::string& name : procedural_object_names())
    if (procedural_parts(name, {})) names.push_back(name);
  return names;
}

std::vector<AnalyticPrimitive> analytic_shapes(const std::string& object,
                                               const ShapeParams& shape) {
  std::vector<AnalyticPrimitive> shapes;
  if (const auto parts = analytic_object(object, shape))
    for (const ProceduralPart& part : *parts) shapes.push_back(part.shape);
  return shapes;
}

TriangleMesh load_object(const std::string& object, const SourceLocation& where,
                         std::vector<std::string>* warnings, const ShapeParams& shape,
                         int64_t import_memory_mib) {
  if (object.rfind(kProcedural, 0) == 0)
    return procedural_object(object.substr(kProcedural.size()), where, shape);
  try {
    return load_mesh(object,
                     {.normalize_to_unit_sphere = true, .import_memory_mib = import_memory_mib},
                     warnings);
  } catch (const Error& e) {
    throw Error(where, fmt::format("key 'scene.object': {}", e.what()));  // the file's own error
  }
}

}  // namespace occam
