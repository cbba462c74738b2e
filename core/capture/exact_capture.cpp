#include "capture/exact_capture.h"

#include <cmath>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "scene/shading.h"

namespace occam {

// Straight stretches of a curved ray cost one Embree ray.
std::vector<RaySegment<double>> traceable_pieces(const Camera<double>& camera,
                                                 const glm::dvec2& pixel, int samples,
                                                 double tolerance) {
  const PixelRay<double> ray = camera.ray(pixel);
  if (ray.hole) return {};
  if (ray.segment_count > 0)
    return {ray.segments.begin(), ray.segments.begin() + ray.segment_count};
  const double d0 = std::max(ray.depth_begin, 1e-9), d1 = ray.depth_end;
  std::vector<double> depth;
  std::vector<glm::dvec3> point;
  for (int k = 0; k <= samples; ++k) {
    const double d = d0 * std::pow(d1 / d0, double(k) / samples);
    const std::optional<glm::dvec3> x = camera.unproject(pixel, d);
    if (!x) {
      if (!point.empty()) break;  // the curve left the domain: trace what came before
      continue;                   // not yet in it (a hole at small depths)
    }
    depth.push_back(d);
    point.push_back(*x);
  }
  std::vector<RaySegment<double>> chords;
  size_t start = 0;
  while (start + 1 < point.size()) {
    size_t end = start + 1;
    while (end + 1 < point.size()) {  // extend while every inner sample stays on the chord
      const glm::dvec3 a = point[start], b = point[end + 1];
      bool straight = true;
      for (size_t k = start + 1; k <= end && straight; ++k) {
        const double u = (depth[k] - depth[start]) / (depth[end + 1] - depth[start]);
        straight = glm::distance(point[k], glm::mix(a, b, u)) <= tolerance * depth[k];
      }
      if (!straight) break;
      ++end;
    }
    const glm::dvec3 per_depth = (point[end] - point[start]) / (depth[end] - depth[start]);
    chords.push_back(
        {point[start] - depth[start] * per_depth, per_depth, depth[start], depth[end]});
    start = end;
  }
  return chords;
}

ImpostorImage exact_capture(const Scene& scene, const EmbreeTracer& tracer,
                            const Camera<double>& camera, int curve_samples) {
  ImpostorImage out(camera.width(), camera.height());
  std::vector<uint32_t> triangle_offset(scene.objects.size(), 0);
  for (size_t o = 1; o < scene.objects.size(); ++o)
    triangle_offset[o] =
        triangle_offset[o - 1] + uint32_t(scene.objects[o - 1].mesh.triangle_count());

  tbb::parallel_for(
      tbb::blocked_range<int>(0, out.height), [&](const tbb::blocked_range<int>& rows) {
        for (int y = rows.begin(); y != rows.end(); ++y)
          for (int x = 0; x < out.width; ++x) {
            const glm::dvec2 pixel(x + 0.5, y + 0.5);
            for (const RaySegment<double>& seg : traceable_pieces(camera, pixel, curve_samples)) {
              // t is in units of depth because the direction advances one unit of depth.
              const Ray ray{seg.at(seg.depth_begin), seg.per_depth, 0.0,
                            seg.depth_end - seg.depth_begin};
              const Hit hit = tracer.trace(ray);
              if (!hit.hit()) continue;
              const size_t i = size_t(y) * out.width + x;
              const SceneObject& object = scene.objects[hit.object];
              const glm::vec3 n = object.mesh.face_normal(hit.triangle);
              out.depth[i] = float(seg.depth_begin + hit.t);
              out.object[i] = hit.object + 1;
              out.triangle[i] = triangle_offset[hit.object] + hit.triangle;
              out.normal[i] = glm::vec4(n, 0.0f);
              out.colour[i] = glm::vec4(shade(object.albedo, n), 1.0f);
              break;
            }
          }
      });
  return out;
}

}  // namespace occam
