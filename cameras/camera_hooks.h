#pragma once
// Optional static hooks of a camera class Model<T>, which camera_entry (registry.h) picks up
// when the class declares them. Without them a camera still registers: placement then fits only
// its view frame, and the contract suite runs it at its defaults.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "math/bounds.h"
#include "params/param.h"

namespace occam {

// What placement fits an impostor camera to: the object's bounding sphere, seen from the
// impostor centre at `distance` bounding radii, into a square image. Hook:
//   static void fit_to_object(const ObjectView&, ParamSet&);
// sets the camera's own parameters (field of view, pole, ...); the view frame (position,
// look_at, up), resolution and depth range are already set.
struct ObjectView {
  BoundingSphere sphere;  // radius > 0
  glm::dvec3 eye{0.0};    // where the camera sits: the impostor centre, or behind it
  double distance = 3.0;  // |eye - sphere.center| / sphere.radius, over kMargin and margin
  int resolution = 256;   // image width and height
  // The silhouette's margin: the sphere is fitted as if its radius were this much larger. The
  // depth range always keeps kMargin; the field of view takes `margin` (kFovMarginKey).
  static constexpr double kMargin = 1.05;
  double margin = kMargin;

  // The angle between the axis to the centre and the silhouette, margin included (radians).
  double half_angle() const { return std::asin(std::min(1.0, margin / distance)); }
};

// Keys a camera may declare, with these specs, to have its placement tuned: placement
// (impostor/placement.h) reads them before it fits the camera, the camera itself does not.
inline constexpr const char* kDistanceScaleKey = "distance_scale";
inline constexpr const char* kFovMarginKey = "fov_margin";
inline std::vector<ParamSpec> placement_specs() {
  return {
      {kDistanceScaleKey, ParamType::kFloat, 1.0,
       "placement: the eye's distance from the object's centre over the impostor centre's; 1 at "
       "the impostor centre, above 1 pulled back along the same axis (toward the orthographic "
       "camera), below 1 moved in; the field of view and depth range are fitted at that distance",
       0.0, 100.0, true},
      {kFovMarginKey, ParamType::kFloat, ObjectView::kMargin,
       "placement: the field of view holds the bounding sphere as if its radius were this many "
       "times larger; 1 just holds its silhouette, below 1 crops it",
       0.0, 100.0, true},
  };
}

// A named set of parameter overrides. Hook:
//   static std::vector<NamedParams> contract_parameter_sets();
// more sets, beside the defaults, that the camera contract suite (CPU and GPU) runs, so each
// profile or mode of a camera is held to the contract. The name goes into the test's name.
struct NamedParams {
  std::string name;
  ParamSet params;
};

}  // namespace occam
