#pragma once
// Runs a camera's GLSL twin (camera_contract.comp.<camera>: cam_project, cam_unproject and
// cam_ray_speed) over a batch of cases on Vulkan.
#include <span>
#include <vector>

#include "cameras/camera.h"
#include "shaders/camera_case.h"
#include "vk/context.h"

namespace occam::testing {

std::vector<device::CameraAnswer> run_camera_kernel(const vk::Context& context,
                                                    const Camera<float>& camera,
                                                    std::span<const device::CameraCase> cases);

}  // namespace occam::testing
