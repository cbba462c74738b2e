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

// A block of vec4 members only, as the same block in another precision (a camera's block in T,
// declared in its shader text, packed in float for the kernels).
template <typename To, typename From>
To cast_block(const From& from) {
  using FromVec = decltype(from.eye_near);
  constexpr size_t n = sizeof(From) / sizeof(FromVec);
  static_assert(sizeof(From) == n * sizeof(FromVec) && sizeof(To) == n * sizeof(glm::vec4));
  FromVec in[n];
  glm::vec4 out[n];
  std::memcpy(in, &from, sizeof(From));
  for (size_t i = 0; i < n; ++i) out[i] = glm::vec4(in[i]);
  To to;
  std::memcpy(&to, out, sizeof(To));
  return to;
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
