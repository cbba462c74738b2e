#pragma once
// Where each object's triangles start in Scene::merged_mesh(): an impostor texel names its
// triangle there, a ground-truth hit within its object.
#include <cstdint>
#include <vector>

#include "scene/scene.h"

namespace occam {

// offsets[o] + (triangle within object o) is that triangle's index in the merged mesh.
std::vector<uint32_t> triangle_offsets(const Scene& scene);

}  // namespace occam
