#include "scene/triangle_offsets.h"

namespace occam {

std::vector<uint32_t> triangle_offsets(const Scene& scene) {
  std::vector<uint32_t> offsets(scene.objects.size(), 0);
  for (size_t o = 1; o < scene.objects.size(); ++o)
    offsets[o] = offsets[o - 1] + uint32_t(scene.objects[o - 1].mesh.triangle_count());
  return offsets;
}

}  // namespace occam
