#include "render/placement.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "cameras/registry.h"

namespace occam {

ParamSet place_camera(std::string_view camera, const BoundingSphere& sphere,
                      const glm::dvec3& from_direction, int resolution, double distance) {
  const ParamTable& table = find_camera(camera).parameters();
  const double r = std::max(sphere.radius, 1e-9);
  const glm::dvec3 dir = glm::normalize(from_direction);
  // Values it sets are not the user's: say where they came from.
  ParamSet p(SourceLocation{"camera placement (fitted to the object's bounding sphere)"});
  auto put = [&](const char* key, ParamValue v) {
    if (table.find(key)) p.set(key, std::move(v));
  };
  put("position", sphere.center + dir * (distance * r));
  put("look_at", sphere.center);
  // Up: world y unless looking along it.
  put("up", std::abs(dir.y) > 0.99 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0));
  put("width", int64_t(resolution));
  put("height", int64_t(resolution));
  // 5% margin around the sphere's silhouette.
  put("fov_y_deg", 2.0 * std::asin(std::min(1.0, 1.05 / distance)) * 180.0 / std::numbers::pi);
  put("view_height", 2.1 * r);
  put("pole", sphere.center);    // non-pinhole models centred on the object
  put("anchor", sphere.center);  // and those whose parameters live in the object's frame
  put("bounding_radius", r);
  put("near", std::max(1e-3 * r, (distance - 1.05) * r));
  put("far", (distance + 1.05) * r);
  return p;
}

}  // namespace occam

namespace occam {

ParamSet place_camera_at(std::string_view camera, const glm::dvec3& eye,
                         const BoundingSphere& sphere, int resolution) {
  const glm::dvec3 offset = eye - sphere.center;
  const double distance = glm::length(offset) / std::max(sphere.radius, 1e-12);
  if (distance <= 1.05)
    throw Error(fmt::format(
        "the impostor camera at [{}, {}, {}] is inside the object's bounding sphere (radius {})",
        eye.x, eye.y, eye.z, sphere.radius));
  return place_camera(camera, sphere, offset, resolution, distance);
}

}  // namespace occam
