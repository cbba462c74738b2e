// The cases and answers of camera_contract.comp, as tests/camera_contract_test.cpp writes and
// reads them (the same C++ / GLSL subset as shaders/device_interface.h).
#ifndef OCCAM_CAMERA_CASE_H
#define OCCAM_CAMERA_CASE_H

#ifdef __cplusplus
#include "shaders/device_interface.h"
namespace occam::device {
#define OCCAM_CONST inline constexpr
#else
#include "device_interface.h"
#define OCCAM_CONST const
#endif

// camera_contract.comp's bindings, after the camera's block at kCameraBinding.
OCCAM_CONST int kContractCases = 1, kContractAnswers = 2, kContractBindings = 3;

struct CameraCase {
  vec4 world;        // xyz: point to project and to measure ray speed at
  vec4 pixel_depth;  // xy pixel, z depth: input of unproject
  vec4 direction;    // xyz: world direction for ray speed
};

struct CameraAnswer {
  vec4 projected;    // xy pixel, z depth, w 1 if in the domain
  vec4 unprojected;  // xyz point, w 1 if in the domain
  vec4 speed;        // x pixels per unit length, w 1 if in the domain
};

#ifdef __cplusplus
static_assert(sizeof(CameraCase) == 48 && offsetof(CameraCase, direction) == 32);
static_assert(sizeof(CameraAnswer) == 48 && offsetof(CameraAnswer, speed) == 32);
}  // namespace occam::device
#endif

#undef OCCAM_CONST
#endif
