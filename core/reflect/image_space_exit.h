#pragma once
// What the image-space exit methods share: the eye ray enters the glass exactly (the eye sees
// its front surface), a method estimates where the refracted ray meets the back faces, and the
// ray leaves there with the back-face map's normal, or total internal reflection ends it (no
// bounces are followed).
#include <functional>
#include <optional>

#include "reflect/back_face_map.h"
#include "reflect/refraction_rays.h"

namespace occam {

struct ExitEstimate {
  glm::dvec3 point;  // on the back faces
  uint32_t texel;    // the back-face map's texel whose normal the ray leaves with
};

// Where the ray refracted at `entry` (unit normal `n_in` facing the eye, unit eye direction
// `view`) along unit `inside` meets the back faces; none when the method finds no exit.
using ExitEstimator =
    std::function<std::optional<ExitEstimate>(const glm::dvec3& entry, const glm::dvec3& n_in,
                                              const glm::dvec3& view, const glm::dvec3& inside)>;

ExitRays image_space_exit_rays(const GlassSurface& glass, const BackFaceMap& map, const Eye& eye,
                               int resolution, double index, const ExitEstimator& estimate);

}  // namespace occam
