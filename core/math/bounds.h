#pragma once
#include <algorithm>
#include <limits>

#include "math/vector.h"

namespace occam {

struct Bounds3 {
  glm::dvec3 lo{std::numeric_limits<double>::infinity()};
  glm::dvec3 hi{-std::numeric_limits<double>::infinity()};

  bool empty() const { return lo.x > hi.x; }
  void extend(const glm::dvec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void extend(const Bounds3& b) {
    if (b.empty()) return;
    extend(b.lo);
    extend(b.hi);
  }
  glm::dvec3 center() const { return 0.5 * (lo + hi); }
  glm::dvec3 extent() const { return empty() ? glm::dvec3(0.0) : hi - lo; }
};

struct BoundingSphere {
  glm::dvec3 center{0.0};
  double radius = 0.0;
};

}  // namespace occam
