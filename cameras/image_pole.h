#pragma once
// Cameras with an image pole: a point of the image where the projection is singular, around
// which it pushes points out radially (a SPOC's). Code that treats the pole (the precision suite
// sampling beside it, the report of how far from it the worst point lay) asks for this interface,
// never for a camera by name, so a new camera with a pole is sampled the same way.
#include <optional>

#include "cameras/reference_pinhole.h"

namespace occam {

template <typename T>
class HasImagePole : public HasReferencePinhole<T> {
 public:
  // The pole, in the reference pinhole's image (pixels).
  virtual Vec2<T> pole_pixel() const = 0;
  // How far the projection pushes a point at the pole off it, pixels (the SPOC's D).
  virtual T displacement_px() const = 0;
  // The reference pinhole's radius from the pole of a point imaged at radius `r_prime` from it at
  // depth `z`; empty where no point has that image.
  virtual std::optional<T> undistort(T r_prime, T z) const = 0;
};

}  // namespace occam
