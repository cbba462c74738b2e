#pragma once
// Min-max depth pyramid over an impostor: level 0 is the texels, each level above halves the
// resolution (rounding up) and keeps the min and max depth of the covered texels below. Empty
// cells hold min = +big, max = -big, so a ray can skip them at any level.
#include <vector>

#include <glm/glm.hpp>

#include "impostor/impostor_image.h"
#include "shaders/device_interface.h"

namespace occam {

struct DepthPyramid {
  static constexpr float kEmptyMin = device::kEmptyMin;  // as intersect.comp reads them
  static constexpr float kEmptyMax = device::kEmptyMax;

  struct Level {
    int width = 0, height = 0;
    size_t offset = 0;  // into min_max
  };
  std::vector<Level> levels;
  std::vector<glm::vec2> min_max;  // all levels, level 0 first, row-major within each

  explicit DepthPyramid(const ImpostorImage& image);
  DepthPyramid() = default;

  int level_count() const { return int(levels.size()); }
  glm::vec2 cell(int level, int x, int y) const {
    const Level& l = levels[size_t(level)];
    return min_max[l.offset + size_t(y) * l.width + x];
  }
};

}  // namespace occam
