#pragma once
// Standard ray sets for tests and benchmarks.
#include <cstdint>
#include <vector>

#include "math/ray.h"
#include "scene/scene.h"

namespace occam {

// Incoherent rays: origins uniform on a sphere of `distance` bounding radii around the scene, each
// aimed at a uniform random point of the scene's box. Mostly hits, with silhouette grazes among
// them. Unit directions; deterministic for a seed.
std::vector<Ray> aimed_rays(const Scene& scene, size_t count, uint32_t seed, double distance = 3.0);

}  // namespace occam
