#pragma once
// The cameras the camera suites run: every registered one and the test-only ones (tests/cameras/,
// GLSL in tests/shaders/cameras/), which hold the capture and the contract to cases no
// registered camera has, such as straight rays with curved images of lines.
#include <vector>

#include "cameras/fisheye.h"
#include "cameras/registry.h"

namespace occam::testing {

inline const std::vector<CameraEntry>& suite_cameras() {
  static const std::vector<CameraEntry> cameras = [] {
    std::vector<CameraEntry> all = camera_registry();
    all.push_back(camera_entry<FisheyeCamera>());
    return all;
  }();
  return cameras;
}

}  // namespace occam::testing
