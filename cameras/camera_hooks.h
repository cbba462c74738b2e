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
  glm::dvec3 eye{0.0};    // the impostor centre, where the camera sits
  double distance = 3.0;  // |eye - sphere.center| / sphere.radius, over kMargin
  int resolution = 256;   // image width and height
  // The silhouette's margin: the sphere is fitted as if its radius were this much larger.
  static constexpr double kMargin = 1.05;

  // The angle between the axis to the centre and the silhouette, margin included (radians).
  double half_angle() const { return std::asin(std::min(1.0, kMargin / distance)); }
};

// A named set of parameter overrides. Hook:
//   static std::vector<NamedParams> contract_parameter_sets();
// more sets, beside the defaults, that the camera contract suite (CPU and GPU) runs, so each
// profile or mode of a camera is held to the contract. The name goes into the test's name.
struct NamedParams {
  std::string name;
  ParamSet params;
};

}  // namespace occam
