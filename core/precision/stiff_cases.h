#pragma once
// The stiff axes of the precision table: for one camera (and one of its parameter sets), the
// cases that push float32 hardest, each a placed camera and the world points to measure on.
#include <cstdint>
#include <string>
#include <vector>

#include "cameras/registry.h"
#include "precision/float_precision.h"

namespace occam {

struct StiffCase {
  std::string axis;   // "depth range", "scale", "offset", "grazing", "resolution", ...
  std::string value;  // the axis's value, as the table prints it
  ParamSet params;    // the camera, placed
  glm::dvec3 camera_position{0.0};
  std::vector<PrecisionSample> samples;
  std::string error;  // why the camera refused this placement; then there are no samples
};

// The parameter sets both precision tables run a camera with: its defaults, then each set its
// contract suite runs.
std::vector<NamedParams> precision_parameter_sets(const CameraEntry& camera);

// The side of the object both tables place every camera on (impostor/placement.h).
inline const glm::dvec3 kPrecisionFromDirection = glm::normalize(glm::dvec3(0.3, 0.4, 1.0));

// The camera placed on `sphere` as the tables place it (from one fixed side, at `resolution`),
// with `overrides` on top.
ParamSet precision_placement(const CameraEntry& camera, const BoundingSphere& sphere,
                             int resolution, const ParamSet& overrides);
// Where that placement puts the camera.
glm::dvec3 precision_camera_position(const BoundingSphere& sphere);

// Every case for `camera` with `overrides` on top of its placement; `samples` points each,
// from `seed`. Cameras whose rays are polylines also get points beside their pieces' planes,
// and a SPOC points beside its pole.
std::vector<StiffCase> stiff_cases(const CameraEntry& camera, const ParamSet& overrides,
                                   size_t samples, uint64_t seed);

}  // namespace occam
