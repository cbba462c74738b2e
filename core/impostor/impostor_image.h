#pragma once
// A camera's image of the scene: per texel the depth along that camera's ray, colour, normal,
// object id and triangle id. Both capture paths (raster and exact) produce one.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace occam {

struct ImpostorImage {
  static constexpr uint32_t kEmpty = 0;

  int width = 0;
  int height = 0;
  std::vector<float> depth;        // the camera's depth; 0 where empty
  std::vector<glm::vec4> colour;   // shaded rgb, alpha 1 where covered
  std::vector<glm::vec4> normal;   // unit geometric normal (xyz)
  std::vector<uint32_t> object;    // object index + 1; kEmpty where no surface
  std::vector<uint32_t> triangle;  // triangle index in the scene's merged mesh

  ImpostorImage() = default;
  ImpostorImage(int w, int h)
      : width(w),
        height(h),
        depth(size_t(w) * h, 0.0f),
        colour(size_t(w) * h, glm::vec4(0.0f)),
        normal(size_t(w) * h, glm::vec4(0.0f)),
        object(size_t(w) * h, kEmpty),
        triangle(size_t(w) * h, 0u) {}

  size_t size() const { return depth.size(); }
  bool covered(size_t i) const { return object[i] != kEmpty; }
  size_t covered_count() const {
    size_t n = 0;
    for (uint32_t o : object) n += o != kEmpty;
    return n;
  }
};

}  // namespace occam
