#pragma once
// Scenes and ray sets shared by the benchmarks, built once per size and cached.
#include <map>
#include <memory>
#include <vector>

#include "cameras/registry.h"
#include "groundtruth/embree_tracer.h"
#include "groundtruth/ray_sets.h"
#include "impostor/placement.h"
#include "scene/object_source.h"
#include "scene/uniform_subdivision.h"
#include "vk/context.h"

namespace occam::bench {

// The process's Vulkan context, or nullptr where there is none (benchmarks then skip).
inline vk::Context* bench_context() {
  static std::unique_ptr<vk::Context> c = [] {
    try {
      return std::make_unique<vk::Context>();
    } catch (const std::exception&) {
      return std::unique_ptr<vk::Context>();
    }
  }();
  return c.get();
}

// The real mesh the benchmarks scale: Debian's assimp test model Wuson (3,732 triangles), at
// bounding radius 1 about the origin.
constexpr const char* kBenchMesh = "assimp:PLY/Wuson.ply";

// The bench mesh uniformly subdivided (scene/uniform_subdivision.h: the same surface, no
// smoothing) to at least `triangles` triangles, with its Embree BVH. The count is the base
// count times a square, so rows report the actual count beside the requested one.
struct BenchScene {
  Scene scene;
  std::unique_ptr<EmbreeTracer> tracer;
};

inline const BenchScene& bench_scene(size_t triangles) {
  static const TriangleMesh base = load_object(kBenchMesh, SourceLocation{"bench_scenes.h"});
  static std::map<size_t, std::unique_ptr<BenchScene>> cache;
  auto& slot = cache[triangles];
  if (!slot) {
    slot = std::make_unique<BenchScene>();
    const int splits = splits_for_triangles(base.triangle_count(), triangles);
    slot->scene.objects.push_back({"wuson", subdivide_uniform(base, splits)});
    slot->tracer = std::make_unique<EmbreeTracer>(slot->scene);
  }
  return *slot;
}

// Coherent: one ray per pixel of a pinhole camera framing the object.
inline std::vector<Ray> camera_rays(const Scene& scene, int resolution) {
  const auto camera = make_camera<double>(
      "pinhole", place_camera("pinhole", scene.bounding_sphere(), {0.3, 0.4, 1.0}, resolution));
  std::vector<Ray> rays;
  rays.reserve(size_t(resolution) * resolution);
  for (int y = 0; y < resolution; ++y)
    for (int x = 0; x < resolution; ++x) {
      const RaySegment<double> s = camera->ray({x + 0.5, y + 0.5}).segments[0];
      rays.push_back({s.at(s.depth_begin), glm::normalize(s.per_depth)});
    }
  return rays;
}

}  // namespace occam::bench
