#pragma once
// The planar pinhole's math, the text its kernels run (shaders/common/view_frame.glsl and
// pinhole_math.glsl), included here in a class template over the camera's precision: the C++
// pinhole, and the cameras built on a reference pinhole, call it as the kernels do.
#include <glm/glm.hpp>

#include "shaders/device_dialect.h"
#include "shaders/device_interface.h"

namespace occam::device_math {

template <typename T>
struct PinholeMath {
  OCCAM_DIALECT_TYPES(T)

  // device::PinholeBlock, in T.
  OCCAM_BLOCK(PinholeBlock, OCCAM_PINHOLE_MEMBERS);
  PinholeBlock cam{};

#include "shaders/common/pinhole_math.glsl"
#include "shaders/common/view_frame.glsl"
};

}  // namespace occam::device_math

namespace occam::device_math {

// The pinhole camera's own text (shaders/cameras/pinhole.glsl): PinholeMath with the cam_*
// functions its kernels call, which the CPU search calls as they do (intersect/kernel_search.h).
template <typename T>
struct PinholeCameraMath {
  OCCAM_DIALECT_TYPES(T)

  OCCAM_BLOCK(PinholeBlock, OCCAM_PINHOLE_MEMBERS);
  PinholeBlock cam{};

#undef OCCAM_CAMERA_GLSL  // the text's kernel guard: each camera's math includes its own text
#include "shaders/cameras/pinhole.glsl"
};

}  // namespace occam::device_math
