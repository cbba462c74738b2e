#pragma once
// A world ray, which every search method, metric and tracer takes, and the hit the exact tracers
// (Embree and the float64 brute force) answer it with.
#include <cstdint>
#include <limits>

#include <glm/glm.hpp>

namespace occam {

struct Ray {
  glm::dvec3 origin{0.0};
  glm::dvec3 direction{0, 0, 1};  // need not be unit; t is in units of |direction|
  double t_min = 0.0;
  double t_max = std::numeric_limits<double>::infinity();
};

struct Hit {
  static constexpr uint32_t kNone = 0xffffffffu;
  double t = std::numeric_limits<double>::infinity();
  uint32_t object = kNone;    // index into Scene::objects
  uint32_t triangle = kNone;  // triangle within that object
  glm::vec3 normal{0.0f};     // unit geometric normal

  bool hit() const { return object != kNone; }
};

}  // namespace occam
