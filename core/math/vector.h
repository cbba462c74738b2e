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

// Component-wise least and greatest, written out so they inline: glm's min and max on vectors
// call through a function pointer, which the compiler may leave in place in hot loops.
template <typename T>
Vec3<T> least(const Vec3<T>& a, const Vec3<T>& b) {
  return {b.x < a.x ? b.x : a.x, b.y < a.y ? b.y : a.y, b.z < a.z ? b.z : a.z};
}
template <typename T>
Vec3<T> greatest(const Vec3<T>& a, const Vec3<T>& b) {
  return {b.x > a.x ? b.x : a.x, b.y > a.y ? b.y : a.y, b.z > a.z ? b.z : a.z};
}

}  // namespace occam
