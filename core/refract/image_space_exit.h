#pragma once
// What the image-space exit methods share: the eye ray enters the glass exactly (the eye sees
// its front surface), a method estimates where the refracted ray meets the glass's faces, and
// the ray leaves there with the normal the method read, or reflects totally inside. A method
// follows up to a stated number of internal reflections; one more ends the path.
#include <functional>
#include <optional>

#include "refract/glass_face_map.h"
#include "refract/refraction_rays.h"

namespace occam {

// A ray inside the glass: from `from` along unit `direction`, after `bounce` internal
// reflections. At bounce 0 it has just entered at `from`, where the surface's unit normal
// `n_in` faces the eye and unit `view` is the eye ray's direction.
struct InsideRay {
  glm::dvec3 from, direction;
  int bounce;
  glm::dvec3 n_in, view;
};

struct ExitEstimate {
  glm::dvec3 point;   // on the glass's faces
  glm::dvec3 normal;  // outward, unit, as the method read it there
};

// Where the ray meets the glass's faces; none when the method finds no crossing.
using ExitEstimator = std::function<std::optional<ExitEstimate>(const InsideRay&)>;

// The rays a method sends on for every eye pixel that enters the glass, following up to
// `bounces_followed` internal reflections (a path that reflects once more ends in TIR).
ExitRays image_space_exit_rays(const GlassSurface& glass, const Eye& eye, int resolution,
                               double index, int bounces_followed, const ExitEstimator& estimate);

}  // namespace occam
