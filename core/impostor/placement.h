#pragma once
// Default placement of an impostor camera: on a given side of the object's bounding sphere,
// aimed at its centre, with a depth range that fits the sphere; the camera's fit_to_object hook
// (cameras/camera_hooks.h) fits its own parameters, such as the field of view. A camera that
// declares the placement keys (placement_specs: distance_scale, fov_margin) has its eye moved
// along the same axis and its fit made with that margin, as its given values say.
#include <string_view>

#include "cameras/registry.h"
#include "math/bounds.h"
#include "params/param.h"

namespace occam {

// View-frame values the camera's table does not declare are left out, so this works for any
// camera. `distance` is in bounding radii from the centre. `given` holds the user's keys of the
// camera: placement reads its placement keys, checked against the camera's table, and sets all
// of them over its own values.
ParamSet place_camera(const CameraEntry& camera, const BoundingSphere& sphere,
                      const glm::dvec3& from_direction, int resolution, double distance = 3.0,
                      const ParamSet& given = {});
ParamSet place_camera(std::string_view camera, const BoundingSphere& sphere,
                      const glm::dvec3& from_direction, int resolution, double distance = 3.0,
                      const ParamSet& given = {});

// An impostor camera at `eye` (for instance the reflector's centre) aimed at the sphere's centre,
// with a field of view and depth range that just fit the sphere.
ParamSet place_camera_at(std::string_view camera, const glm::dvec3& eye,
                         const BoundingSphere& sphere, int resolution, const ParamSet& given = {});

}  // namespace occam
