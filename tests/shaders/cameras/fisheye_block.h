// The test fisheye's camera block, read by fisheye.glsl and written by tests/cameras/fisheye.cpp
// (the same C++ / GLSL subset as shaders/device_interface.h).
#ifndef OCCAM_FISHEYE_BLOCK_H
#define OCCAM_FISHEYE_BLOCK_H

#ifdef __cplusplus
#include "shaders/device_interface.h"
namespace occam::device {
#else
#include "device_interface.h"
#endif

struct FisheyeBlock {
  vec4 eye_near;   // xyz eye, w near
  vec4 right_far;  // xyz right axis, w far
  vec4 down;       // xyz image-down axis
  vec4 forward;    // xyz optical axis
  vec4 lens;       // pixels per radian, largest angle off the axis, image centre
  vec4 image;      // width, height
};

#ifdef __cplusplus
static_assert(offsetof(FisheyeBlock, lens) == 64 && sizeof(FisheyeBlock) == 96);
}  // namespace occam::device
#endif
#endif
