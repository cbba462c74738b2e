#include "impostor/placement.h"

#include <cmath>

#include <fmt/format.h>

namespace occam {

ParamSet place_camera(const CameraEntry& camera, const BoundingSphere& sphere,
                      const glm::dvec3& from_direction, int resolution, double distance) {
  const ParamTable& table = camera.parameters();
  const double r = std::max(sphere.radius, 1e-9);
  const glm::dvec3 dir = glm::normalize(from_direction);
  // Values it sets are not the user's: say where they came from.
  ParamSet p(SourceLocation{"camera placement (fitted to the object's bounding sphere)"});
  auto put = [&](const char* key, ParamValue v) {
    if (table.find(key)) p.set(key, std::move(v));
  };
  // The view frame and image every frame-based camera shares (view_frame_specs, image_specs).
  const ObjectView view{
      {sphere.center, r}, sphere.center + dir * (distance * r), distance, resolution};
  put("position", view.eye);
  put("look_at", sphere.center);
  // Up: world y unless looking along it.
  put("up", std::abs(dir.y) > 0.99 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0));
  put("width", int64_t(resolution));
  put("height", int64_t(resolution));
  put("near", std::max(1e-3 * r, (distance - ObjectView::kMargin) * r));
  put("far", (distance + ObjectView::kMargin) * r);
  // The rest is the camera's own: field of view, pole, anchor, ...
  if (camera.fit_to_object) camera.fit_to_object(view, p);
  return p;
}

ParamSet place_camera(std::string_view camera, const BoundingSphere& sphere,
                      const glm::dvec3& from_direction, int resolution, double distance) {
  return place_camera(find_camera(camera), sphere, from_direction, resolution, distance);
}

ParamSet place_camera_at(std::string_view camera, const glm::dvec3& eye,
                         const BoundingSphere& sphere, int resolution) {
  const glm::dvec3 offset = eye - sphere.center;
  const double distance = glm::length(offset) / std::max(sphere.radius, 1e-12);
  if (distance <= ObjectView::kMargin)
    throw Error(fmt::format(
        "the impostor camera at [{}, {}, {}] is inside the object's bounding sphere (radius {})",
        eye.x, eye.y, eye.z, sphere.radius));
  return place_camera(camera, sphere, offset, resolution, distance);
}

}  // namespace occam
