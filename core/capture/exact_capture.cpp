#include "capture/exact_capture.h"

#include <memory>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "capture/ray_chords.h"
#include "groundtruth/occupancy_grid.h"
#include "scene/shading.h"
#include "scene/triangle_offsets.h"

namespace occam {

namespace {

// The chords' tolerance, in units of depth (traceable_pieces' default).
constexpr double kChordTolerance = 1e-7;

// Traces one texel's chords in order and keeps the first hit; with a grid, stretches and chords
// whose box meets no triangle are passed over without Embree.
class TexelTrace final : public ChordVisitor {
 public:
  TexelTrace(const EmbreeTracer& tracer, const OccupancyGrid* grid)
      : tracer_(tracer), grid_(grid) {}

  bool box_is_empty(const glm::dvec3& lo, const glm::dvec3& hi) const override {
    return grid_ && !grid_->may_meet(lo, hi);
  }
  bool chord(const RaySegment<double>& seg) override {
    const glm::dvec3 a = seg.at(seg.depth_begin), b = seg.at(seg.depth_end);
    if (box_is_empty(least(a, b), greatest(a, b))) return false;
    // t is in units of depth because the direction advances one unit of depth.
    hit = tracer_.trace(Ray{a, seg.per_depth, 0.0, seg.depth_end - seg.depth_begin});
    depth = seg.depth_begin + hit.t;
    return hit.hit();
  }

  Hit hit;
  double depth = 0;

 private:
  const EmbreeTracer& tracer_;
  const OccupancyGrid* grid_;
};

}  // namespace

ImpostorImage exact_capture(const Scene& scene, const EmbreeTracer& tracer,
                            const Camera<double>& camera, int curve_samples) {
  ImpostorImage out(camera.width(), camera.height());
  const std::vector<uint32_t> triangle_offset = triangle_offsets(scene);
  // Curved rays are where a stretch can be skipped; straight ones go to Embree whole.
  const CameraCaps caps = camera.caps();
  std::unique_ptr<OccupancyGrid> grid;
  if (!caps.linear_rays && !caps.piecewise_linear_rays)
    grid = std::make_unique<OccupancyGrid>(scene);

  tbb::parallel_for(tbb::blocked_range<int>(0, out.height), [&](const tbb::blocked_range<int>&
                                                                    rows) {
    CurveSampleDepths depths;
    for (int y = rows.begin(); y != rows.end(); ++y)
      for (int x = 0; x < out.width; ++x) {
        TexelTrace trace(tracer, grid.get());
        walk_ray_chords(camera, {x + 0.5, y + 0.5}, curve_samples, kChordTolerance, depths, trace);
        if (!trace.hit.hit()) continue;
        const size_t i = size_t(y) * out.width + x;
        const SceneObject& object = scene.objects[trace.hit.object];
        const glm::vec3 n = object.mesh.face_normal(trace.hit.triangle);
        out.depth[i] = float(trace.depth);
        out.object[i] = trace.hit.object + 1;
        out.triangle[i] = triangle_offset[trace.hit.object] + trace.hit.triangle;
        out.normal[i] = glm::vec4(n, 0.0f);
        out.colour[i] = glm::vec4(shade(object.albedo, n), 1.0f);
      }
  });
  return out;
}

}  // namespace occam
