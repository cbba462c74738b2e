#pragma once
// Non-pinhole cameras built around a pinhole with the same centre of projection (a SPOC's
// reference camera, a graph camera's root). What that pinhole sees is the baseline their extra
// samples are counted against: a silhouette sample is one the reference pinhole cannot see.
#include "cameras/pinhole/pinhole.h"

namespace occam {

template <typename T>
class HasReferencePinhole {
 public:
  virtual ~HasReferencePinhole() = default;
  virtual const PinholeCamera<T>& reference() const = 0;
  // Linear resolution given up against a pinhole of the same image size (a wider field of view).
  virtual T resolution_lost() const { return T(0); }
};

}  // namespace occam
