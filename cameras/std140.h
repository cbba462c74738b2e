#pragma once
// Camera blocks as the kernels read them: the structs of shaders/device_interface.h, filled by
// member name, always in float.
#include <cstddef>
#include <cstring>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>

#include "shaders/device_interface.h"

namespace occam {

inline glm::vec4 block_vec4(double x, double y = 0, double z = 0, double w = 0) {
  return {float(x), float(y), float(z), float(w)};
}

template <typename V>
glm::vec4 block_vec3_w(const V& v, double w) {
  return block_vec4(double(v.x), double(v.y), double(v.z), w);
}

// The bytes of a block, for its uniform buffer.
template <typename Block>
std::vector<std::byte> block_bytes(const Block& block) {
  static_assert(std::is_trivially_copyable_v<Block> && sizeof(Block) % 16 == 0);
  std::vector<std::byte> bytes(sizeof(Block));
  std::memcpy(bytes.data(), &block, sizeof(Block));
  return bytes;
}

}  // namespace occam
