#pragma once
// std140 packing for camera blocks. Every camera block is an array of vec4 so that the C++ and
// GLSL layouts cannot drift through alignment rules.
#include <cstddef>
#include <cstring>
#include <vector>

#include <glm/glm.hpp>

namespace occam {

class Std140Writer {
 public:
  Std140Writer& vec4(double x, double y = 0, double z = 0, double w = 0) {
    const glm::vec4 v{static_cast<float>(x), static_cast<float>(y), static_cast<float>(z),
                      static_cast<float>(w)};
    const size_t at = bytes_.size();
    bytes_.resize(at + sizeof v);
    std::memcpy(bytes_.data() + at, &v, sizeof v);
    return *this;
  }
  template <typename V>
  Std140Writer& vec3_w(const V& v, double w) {
    return vec4(double(v.x), double(v.y), double(v.z), w);
  }
  std::vector<std::byte> take() { return std::move(bytes_); }

 private:
  std::vector<std::byte> bytes_;
};

}  // namespace occam
