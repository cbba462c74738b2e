#pragma once
// The Vulkan twins of the search methods (intersect.comp.<camera>) and of the cube-map methods
// (envmap.comp). The impostor is uploaded once; each run uploads rays and reads outcomes back.
#include <cstddef>
#include <memory>
#include <span>

#include "intersect/cube_probe.h"
#include "intersect/impostor_target.h"
#include "intersect/intersect_params.h"
#include "intersect/method.h"
#include "math/ray.h"

namespace occam {
namespace vk {
class Context;
}
class EnvironmentMap;

struct GpuRunTiming {
  double submit_ms = 0;  // steady clock around submit and fence wait of the dispatch alone
  double wall_ms = 0;    // upload, dispatch and readback
};

class GpuIntersector {
 public:
  GpuIntersector(const vk::Context& context, const ImpostorTarget& target);
  ~GpuIntersector();
  GpuIntersector(const GpuIntersector&) = delete;
  GpuIntersector& operator=(const GpuIntersector&) = delete;

  GpuRunTiming run(Method method, const IntersectParams& params, std::span<const Ray> rays,
                   std::span<RayOutcome> out);
  // The ray and outcome buffers keep the largest batch run so far; this frees what is past
  // `rays` rays (after a timing's large batches, so that a cached stage holds only what its
  // frames need).
  void shrink_batch_buffers(size_t rays);
  size_t batch_capacity() const;  // rays the buffers hold

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class GpuEnvironmentMap {
 public:
  GpuEnvironmentMap(const vk::Context& context, const EnvironmentMap& map);
  ~GpuEnvironmentMap();
  GpuEnvironmentMap(const GpuEnvironmentMap&) = delete;
  GpuEnvironmentMap& operator=(const GpuEnvironmentMap&) = delete;

  // The answers of query.method (envmap by default), as EnvironmentMap::lookup gives them.
  GpuRunTiming run(std::span<const Ray> rays, std::span<RayOutcome> out,
                   const CubeQuery& query = {});
  void shrink_batch_buffers(size_t rays);  // as GpuIntersector's
  size_t batch_capacity() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace occam
