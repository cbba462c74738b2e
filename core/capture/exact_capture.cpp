#include "capture/exact_capture.h"

#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "scene/shading.h"

namespace occam {
namespace {

// The straight pieces to trace for one pixel: the camera's own, or chords of its curve.
PixelRay<double> traceable_pieces(const Camera<double>& camera, const glm::dvec2& pixel,
                                  int samples) {
  PixelRay<double> ray = camera.ray(pixel);
  if (ray.segment_count > 0) return ray;
  PixelRay<double> chords = ray;
  chords.segment_count = 0;
  const double d0 = std::max(ray.depth_begin, 1e-9), d1 = ray.depth_end;
  const int per_segment = std::max(1, samples / PixelRay<double>::kMaxSegments);
  std::optional<glm::dvec3> prev = camera.unproject(pixel, d0);
  double prev_depth = d0;
  for (int k = 1; k <= per_segment * PixelRay<double>::kMaxSegments && prev; ++k) {
    const double depth =
        d0 * std::pow(d1 / d0, double(k) / (per_segment * PixelRay<double>::kMaxSegments));
    std::optional<glm::dvec3> next = camera.unproject(pixel, depth);
    if (!next) break;
    if (k % per_segment == 0) {  // one chord per group, so at most kMaxSegments
      const glm::dvec3 per_depth = (*next - *prev) / (depth - prev_depth);
      chords.segments[chords.segment_count++] = {*prev - prev_depth * per_depth, per_depth,
                                                 prev_depth, depth};
      prev = next;
      prev_depth = depth;
    }
  }
  return chords;
}

}  // namespace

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
            const PixelRay<double> pieces = traceable_pieces(camera, pixel, curve_samples);
            for (int s = 0; s < pieces.segment_count; ++s) {
              const RaySegment<double>& seg = pieces.segments[s];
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
