#include "scene/shape_parameters.h"

#include <cmath>

#include <fmt/format.h>

#include "scene/object_source.h"

namespace occam {

const ParamTable& shape_parameters() {
  const double cube = 1.0 / std::sqrt(3.0);  // corners on the unit sphere
  static const ParamTable table({
      {"level", ParamType::kInt, int64_t(0),
       "tessellation level of every part (segments per ring, rings, squares per box side); 0: "
       "each shape's own (48 for spheres and the torus, 16 for the cube, 24 for the room)",
       0, 1024},
      {"torus_major", ParamType::kFloat, 0.7, "torus: radius of the ring's centre line", 0.0, 1e6,
       true},
      {"torus_minor", ParamType::kFloat, 0.3,
       "torus: radius of the tube; less than torus_major (a ring torus)", 0.0, 1e6, true},
      {"torus_axis", ParamType::kVec3, glm::dvec3(1, 0, 0),
       "torus: its axis of symmetry (the default looks through the hole from +x)"},
      {"back_center", ParamType::kVec3, glm::dvec3(-0.35, 0, 0),
       "two_spheres: the back one's centre"},
      {"back_radius", ParamType::kFloat, 0.6, "two_spheres: the back one's radius", 0.0, 1e6, true},
      {"front_center", ParamType::kVec3, glm::dvec3(0.4, 0.15, 0.05),
       "two_spheres: the front one's centre (toward +x, hiding part of the back one)"},
      {"front_radius", ParamType::kFloat, 0.45, "two_spheres: the front one's radius", 0.0, 1e6,
       true},
      {"box_half_extents", ParamType::kVec3, glm::dvec3(cube), "cube: half its size along x, y, z"},
      {"wall_center", ParamType::kVec3, glm::dvec3(-0.5, 0, 0), "pillar_room: the wall's centre"},
      {"wall_half_extents", ParamType::kVec3, glm::dvec3(0.04, 0.6, 0.6),
       "pillar_room: half the wall's size along x, y, z"},
      {"pillar_center", ParamType::kVec3, glm::dvec3(0.3, 0, 0),
       "pillar_room: the pillar's centre (in front of the wall, toward +x)"},
      {"pillar_half_extents", ParamType::kVec3, glm::dvec3(0.12, 0.6, 0.12),
       "pillar_room: half the pillar's size along x, y, z"},
  });
  return table;
}

const ParamValue& ShapeParams::at(const std::string& key) const {
  if (auto it = values_.find(key); it != values_.end()) return it->second.value;
  const ParamSpec* spec = shape_parameters().find(key);
  if (!spec) throw Error(fmt::format("internal: no shape parameter '{}'", key));
  return spec->default_value;
}

double ShapeParams::number(const std::string& key) const {
  return number_of(at(key));
}

int64_t ShapeParams::integer(const std::string& key) const {
  return std::get<int64_t>(at(key));
}

glm::dvec3 ShapeParams::vec3(const std::string& key) const {
  return std::get<glm::dvec3>(at(key));
}

void ShapeParams::fail(const std::string& key, const std::string& what,
                       const std::string& expected) const {
  const auto it = values_.find(key);
  throw Error(
      it != values_.end() ? it->second.where : SourceLocation{"[shape] defaults"},
      fmt::format("key 'shape.{}' = {}: {}; expected {}", key, to_string(at(key)), what, expected));
}

std::vector<std::string> shape_keys(const std::string& object) {
  constexpr std::string_view kProcedural = "procedural:";
  if (object.rfind(kProcedural, 0) != 0) return {};
  const std::string name = object.substr(kProcedural.size());
  if (name == "torus") return {"level", "torus_major", "torus_minor", "torus_axis"};
  if (name == "two_spheres")
    return {"level", "back_center", "back_radius", "front_center", "front_radius"};
  if (name == "cube") return {"level", "box_half_extents"};
  if (name == "pillar_room")
    return {"level", "wall_center", "wall_half_extents", "pillar_center", "pillar_half_extents"};
  if (name == "sphere") return {"level"};
  return {};
}

std::vector<std::string> objects_reading(const std::string& key) {
  std::vector<std::string> objects;
  for (const std::string& name : procedural_object_names()) {
    const std::string object = "procedural:" + name;
    for (const std::string& k : shape_keys(object))
      if (k == key) objects.push_back(object);
  }
  return objects;
}

}  // namespace occam
