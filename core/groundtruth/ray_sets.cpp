#include "groundtruth/ray_sets.h"

#include <cmath>
#include <numbers>
#include <random>

namespace occam {

std::vector<Ray> aimed_rays(const Scene& scene, size_t count, uint32_t seed, double distance) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Bounds3 box = scene.bounds();
  const BoundingSphere sphere = scene.bounding_sphere();
  std::vector<Ray> rays(count);
  for (Ray& r : rays) {
    const double z = 2 * u(rng) - 1, phi = 2 * std::numbers::pi * u(rng);
    const double s = std::sqrt(1 - z * z);
    r.origin = sphere.center +
               distance * sphere.radius * glm::dvec3(s * std::cos(phi), z, s * std::sin(phi));
    const glm::dvec3 target = box.lo + (box.hi - box.lo) * glm::dvec3(u(rng), u(rng), u(rng));
    r.direction = glm::normalize(target - r.origin);
  }
  return rays;
}

}  // namespace occam
