#pragma once
// A float64 closest-hit tracer that tests every triangle. Slow on purpose: it is the independent
// check of Embree on small scenes.
#include "math/ray.h"
#include "scene/scene.h"

namespace occam {

class BruteForceTracer {
 public:
  explicit BruteForceTracer(const Scene& scene) : scene_(scene) {}
  Hit trace(const Ray& ray) const;

 private:
  const Scene& scene_;
};

}  // namespace occam
