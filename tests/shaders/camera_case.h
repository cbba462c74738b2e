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

#define OCCAM_CAMERA_CASE_MEMBERS(M, A)                                        \
  M(vec4, world)       /* xyz: point to project and to measure ray speed at */ \
  M(vec4, pixel_depth) /* xy pixel, z depth: input of unproject */             \
  M(vec4, direction)   /* xyz: world direction for ray speed */
OCCAM_BLOCK(CameraCase, OCCAM_CAMERA_CASE_MEMBERS);

#define OCCAM_CAMERA_ANSWER_MEMBERS(M, A)                            \
  M(vec4, projected)   /* xy pixel, z depth, w 1 if in the domain */ \
  M(vec4, unprojected) /* xyz point, w 1 if in the domain */         \
  M(vec4, speed)       /* x pixels per unit length, w 1 if in the domain */
OCCAM_BLOCK(CameraAnswer, OCCAM_CAMERA_ANSWER_MEMBERS);

#ifdef __cplusplus
static_assert(sizeof(CameraCase) == 48 && offsetof(CameraCase, direction) == 32);
static_assert(sizeof(CameraAnswer) == 48 && offsetof(CameraAnswer, speed) == 32);
// camera_contract.comp's storage blocks, for the layout test.
inline std::vector<BlockLayout> contract_block_layouts() {
  return {CameraCase::block_layout(), CameraAnswer::block_layout()};
}
}  // namespace occam::device
#endif

#undef OCCAM_CONST
#endif
