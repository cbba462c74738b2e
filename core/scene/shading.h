#pragma once
// The colour a surface sample gets, shared by ground truth and capture so that images compare.
// shaders/common/shading.glsl is its GPU twin; keep the two in step.
#include <cmath>

#include <glm/glm.hpp>

namespace occam {

inline glm::vec3 shade(const glm::vec3& albedo, const glm::vec3& normal) {
  const glm::vec3 light = glm::normalize(glm::vec3(0.4f, 0.8f, 0.45f));
  // Two-sided: mesh winding from files is not reliable.
  return albedo * (0.25f + 0.75f * std::abs(glm::dot(normal, light)));
}

}  // namespace occam
