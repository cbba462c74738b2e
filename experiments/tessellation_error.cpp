// How far Embree on each procedural object's tessellation is from its analytic surface, level by
// level: the tessellation's share of every error measured against Embree. Prints a Markdown
// table (the README's), from incoherent rays aimed at each object.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "groundtruth/analytic_tracer.h"
#include "groundtruth/embree_tracer.h"
#include "groundtruth/ray_sets.h"
#include "scene/object_source.h"
#include "scene/scene.h"

int main() {
  using namespace occam;
  constexpr size_t kRays = 100000;
  fmt::print(
      "| object | level | triangles | same hit or miss | position error mean | p99 | max |\n"
      "| --- | --- | --- | --- | --- | --- | --- |\n");
  for (const std::string name : {"sphere", "torus", "two_spheres", "cube", "pillar_room"}) {
    const auto parts = analytic_object("procedural:" + name);
    const std::vector<AnalyticPrimitive> shapes = analytic_shapes("procedural:" + name);
    for (int level : {8, 16, 32, 48, 96, 192}) {
      Scene scene;
      for (const AnalyticPrimitive& s : shapes)
        scene.objects.push_back({name, tessellate(s, level)});
      const EmbreeTracer tracer(scene);
      const std::vector<Ray> rays = aimed_rays(scene, kRays, 12111);
      std::vector<Hit> embree(rays.size());
      tracer.trace(rays, embree);
      size_t same = 0;
      std::vector<double> errors;
      for (size_t i = 0; i < rays.size(); ++i) {
        const Hit exact = trace_analytic(shapes, rays[i]);
        same += exact.hit() == embree[i].hit();
        if (exact.hit() && embree[i].hit())
          errors.push_back(std::abs(exact.t - embree[i].t));  // unit rays, bounding radius ~1
      }
      std::sort(errors.begin(), errors.end());
      double sum = 0;
      for (double e : errors) sum += e;
      fmt::print("| {} | {}{} | {} | {:.3f}% | {:.2e} | {:.2e} | {:.2e} |\n", name, level,
                 level == parts->front().level ? " (used)" : "", scene.triangle_count(),
                 100.0 * double(same) / double(rays.size()),
                 errors.empty() ? 0.0 : sum / double(errors.size()),
                 errors.empty() ? 0.0 : errors[errors.size() * 99 / 100],
                 errors.empty() ? 0.0 : errors.back());
    }
  }
  return 0;
}
