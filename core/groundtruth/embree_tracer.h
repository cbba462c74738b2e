#pragma once
// Ground truth: closest hits against the real meshes with Embree 3. This is the only file pair
// that includes Embree; the rest of occam sees Ray and Hit.
#include <memory>
#include <span>
#include <string>

#include "math/ray.h"
#include "scene/scene.h"

namespace occam {

class EmbreeTracer {
 public:
  // Builds the BVH once for the scene's objects. `threads` = 0 lets Embree use every core.
  explicit EmbreeTracer(const Scene& scene, int threads = 0);
  ~EmbreeTracer();
  EmbreeTracer(const EmbreeTracer&) = delete;
  EmbreeTracer& operator=(const EmbreeTracer&) = delete;

  Hit trace(const Ray& ray) const;
  // Bytes Embree holds for the scene: the BVH, the vertex and index buffers it copied.
  size_t device_bytes() const;
  // Traces a batch over all cores; hits[i] answers rays[i].
  void trace(std::span<const Ray> rays, std::span<Hit> hits) const;

  static std::string version();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace occam
