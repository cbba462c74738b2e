#include "impostor/placement.h"

#include <cmath>

#include <fmt/format.h>

namespace occam {
namespace {

// The placement keys' values: the user's, checked against the camera's table, or the defaults
// (1 and kMargin where the camera declares none).
struct PlacementKeys {
  double distance_scale = 1.0;
  double fov_margin = ObjectView::kMargin;
};

// A placement key the user gave beside a key it cannot be combined with.
void refuse_both(const ResolvedParams& r, const char* key, const char* other, const char* why) {
  if (r.given(key) && r.given(other))
    r.fail(key, fmt::format("{}; '{}' is given too ({}); expected one of them", why, other,
                            r.where(other).str()));
}

PlacementKeys placement_keys(const CameraEntry& camera, const ParamSet& given, double distance) {
  PlacementKeys keys;
  const ParamTable& table = camera.parameters();
  const bool scales = table.find(kDistanceScaleKey), margins = table.find(kFovMarginKey);
  if (!scales && !margins) return keys;
  const ResolvedParams r = resolve(table, given, "camera '" + std::string(camera.name) + "'");
  if (scales) {
    keys.distance_scale = r.get_float(kDistanceScaleKey);
    refuse_both(r, kDistanceScaleKey, "position", "it moves the placed eye");
    if (distance * keys.distance_scale <= ObjectView::kMargin)
      r.fail(kDistanceScaleKey,
             fmt::format("it puts the eye {:.4g} bounding radii from the object's centre, inside "
                         "its bounding sphere with the margin {}; expected over {:.4g}",
                         distance * keys.distance_scale, ObjectView::kMargin,
                         ObjectView::kMargin / distance));
  }
  if (margins) {
    keys.fov_margin = r.get_float(kFovMarginKey);
    refuse_both(r, kFovMarginKey, "fov_y_deg", "it fits the field of view");
    refuse_both(r, kFovMarginKey, "fx", "it fits the field of view");
    const double d = distance * keys.distance_scale;
    if (keys.fov_margin >= d)
      r.fail(kFovMarginKey,
             fmt::format("a sphere {:.4g} bounding radii wide seen from {:.4g} radii away needs a "
                         "field of view of 180 degrees or more; expected under {:.4g}",
                         keys.fov_margin, d, d));
  }
  return keys;
}

}  // namespace

ParamSet place_camera(const CameraEntry& camera, const BoundingSphere& sphere,
                      const glm::dvec3& from_direction, int resolution, double distance,
                      const ParamSet& given) {
  const ParamTable& table = camera.parameters();
  const double r = std::max(sphere.radius, 1e-9);
  const glm::dvec3 dir = glm::normalize(from_direction);
  const PlacementKeys keys = placement_keys(camera, given, distance);
  const double eye_distance = distance * keys.distance_scale;
  // Values it sets are not the user's: say where they came from.
  ParamSet p(SourceLocation{"camera placement (fitted to the object's bounding sphere)"});
  auto put = [&](const char* key, ParamValue v) {
    if (table.find(key)) p.set(key, std::move(v));
  };
  // The view frame and image every frame-based camera shares (view_frame_specs, image_specs).
  ObjectView view{
      {sphere.center, r}, sphere.center + dir * (eye_distance * r), eye_distance, resolution};
  view.margin = keys.fov_margin;
  put("position", view.eye);
  put("look_at", sphere.center);
  // Up: world y unless looking along it.
  put("up", std::abs(dir.y) > 0.99 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0));
  put("width", int64_t(resolution));
  put("height", int64_t(resolution));
  put("near", std::max(1e-3 * r, (eye_distance - ObjectView::kMargin) * r));
  put("far", (eye_distance + ObjectView::kMargin) * r);
  // The rest is the camera's own: field of view, pole, anchor, ...
  if (camera.fit_to_object) camera.fit_to_object(view, p);
  for (const auto& [key, value] : given.values()) p.set(key, value.value, value.where);
  return p;
}

ParamSet place_camera(std::string_view camera, const BoundingSphere& sphere,
                      const glm::dvec3& from_direction, int resolution, double distance,
                      const ParamSet& given) {
  return place_camera(find_camera(camera), sphere, from_direction, resolution, distance, given);
}

ParamSet place_camera_at(std::string_view camera, const glm::dvec3& eye,
                         const BoundingSphere& sphere, int resolution, const ParamSet& given) {
  const glm::dvec3 offset = eye - sphere.center;
  const double distance = glm::length(offset) / std::max(sphere.radius, 1e-12);
  if (distance <= ObjectView::kMargin)
    throw Error(fmt::format(
        "the impostor camera at [{}, {}, {}] is inside the object's bounding sphere (radius {})",
        eye.x, eye.y, eye.z, sphere.radius));
  return place_camera(camera, sphere, offset, resolution, distance, given);
}

}  // namespace occam
