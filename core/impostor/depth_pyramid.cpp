#include "impostor/depth_pyramid.h"

#include <algorithm>

namespace occam {

DepthPyramid::DepthPyramid(const ImpostorImage& image) {
  levels.push_back({image.width, image.height, 0});
  min_max.resize(image.size());
  for (size_t i = 0; i < image.size(); ++i)
    min_max[i] = image.covered(i) ? glm::vec2(image.depth[i]) : glm::vec2(kEmptyMin, kEmptyMax);
  while (levels.back().width > 1 || levels.back().height > 1) {
    const Level below = levels.back();
    const Level level{(below.width + 1) / 2, (below.height + 1) / 2, min_max.size()};
    min_max.resize(min_max.size() + size_t(level.width) * level.height);
    for (int y = 0; y < level.height; ++y)
      for (int x = 0; x < level.width; ++x) {
        glm::vec2 m(kEmptyMin, kEmptyMax);
        for (int dy = 0; dy < 2; ++dy)
          for (int dx = 0; dx < 2; ++dx) {
            const int bx = std::min(2 * x + dx, below.width - 1),
                      by = std::min(2 * y + dy, below.height - 1);
            const glm::vec2 c = min_max[below.offset + size_t(by) * below.width + bx];
            m = {std::min(m.x, c.x), std::max(m.y, c.y)};
          }
        min_max[level.offset + size_t(y) * level.width + x] = m;
      }
    levels.push_back(level);
  }
}

}  // namespace occam
