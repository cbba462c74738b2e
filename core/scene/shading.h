#pragma once
// The colour a surface sample gets, shared by ground truth and capture so that images compare:
// the capture kernel's text (shaders/common/shading.glsl), included here in float.
#include <glm/glm.hpp>

#include "shaders/device_dialect.h"

namespace occam {
namespace device_math {

struct Shading {
  OCCAM_DIALECT_TYPES(float)
#include "shaders/common/shading.glsl"
};

}  // namespace device_math

inline glm::vec3 shade(const glm::vec3& albedo, const glm::vec3& normal) {
  return device_math::Shading().shade(albedo, normal);
}

}  // namespace occam
