#pragma once
// The rays an impostor must answer: the eye looks at a reflector, and each eye pixel that sees it
// spawns one secondary ray from the surface point. The ray type is an input, so refraction uses
// the same path as reflection.
#include <cstdint>
#include <memory>
#include <vector>

#include "cameras/camera.h"
#include "math/ray.h"
#include "scene/scene.h"

namespace occam {

enum class SecondaryKind { kReflect, kRefract };

struct SecondaryRays {
  int width = 0, height = 0;             // the eye image
  std::vector<Ray> rays;                 // unit directions
  std::vector<uint32_t> pixel;           // eye pixel of each ray
  std::vector<glm::vec3> surface_point;  // on the reflector
  std::vector<glm::vec3> surface_normal;
};

// The eye as a square pinhole camera of `resolution` pixels a side.
std::unique_ptr<Camera<double>> eye_camera(const Eye& eye, int resolution);
// The eye's ray through the centre of `pixel` (row-major index), unit direction.
Ray eye_pixel_ray(const Camera<double>& eye, uint32_t pixel);

// One ray per eye pixel that sees `reflector` (the first reflector hit along the eye ray).
// kRefract bends the ray into the surface with relative index `eta` (n_outside / n_inside);
// total internal reflection cannot happen on entry.
SecondaryRays make_secondary_rays(const Reflector& reflector, const Eye& eye, int resolution,
                                  SecondaryKind kind, double eta = 1.0 / 1.5);

}  // namespace occam
