#pragma once
// Vector types templated on the scalar, so float and double code share one text.
#include <cmath>
#include <glm/glm.hpp>

namespace occam {

template <typename T>
using Vec2 = glm::vec<2, T, glm::defaultp>;
template <typename T>
using Vec3 = glm::vec<3, T, glm::defaultp>;
template <typename T>
using Vec4 = glm::vec<4, T, glm::defaultp>;

template <typename T>
bool is_finite(T x) {
  return std::isfinite(x);
}
template <typename T, int N>
bool is_finite(const glm::vec<N, T, glm::defaultp>& v) {
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

}  // namespace occam
