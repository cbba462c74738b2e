#include "metrics/reference_set.h"

#include <algorithm>
#include <cmath>

#include "cameras/registry.h"
#include "capture/exact_capture.h"
#include "impostor/placement.h"
#include "metrics/silhouette_band.h"
#include "metrics/visibility.h"
#include "util/error.h"

namespace occam {
namespace {

// One texel's world size where the object's centre projects: the unit of the default tolerance.
double footprint_at(const Camera<double>& camera, const glm::dvec3& point) {
  const auto ip = camera.project(point);
  if (!ip) return 0.0;
  const auto a = camera.unproject(ip->pixel, ip->depth);
  const auto b = camera.unproject(ip->pixel + glm::dvec2(1.0, 0.0), ip->depth);
  return a && b ? glm::distance(*a, *b) : 0.0;
}

}  // namespace

double pinhole_texel_footprint(const glm::dvec3& centre, const BoundingSphere& bounds,
                               int resolution) {
  const auto camera = make_camera<double>(
      kReferenceCameraModel, place_camera_at(kReferenceCameraModel, centre, bounds, resolution));
  return footprint_at(*camera, bounds.center);
}

int band_texels_for(double width, double footprint) {
  if (!(width > 0)) return 0;
  if (!(footprint > 0))
    throw Error("the reference's texel footprint is 0: no band width in texels");
  return std::max(1, int(std::lround(width / footprint)));
}

ReferenceSet build_reference_set(const Scene& scene, const EmbreeTracer& tracer,
                                 const BoundingSphere& bounds, const glm::dvec3& centre,
                                 const SecondaryRays& rays, std::span<const Hit> truth,
                                 const ReferenceOptions& options) {
  ReferenceSet ref;
  ref.options = options;
  ref.centre = centre;
  ref.bounds = bounds;
  ref.tracer = &tracer;
  ref.camera_params = place_camera_at(kReferenceCameraModel, centre, bounds, options.resolution);
  ref.camera = make_camera<double>(kReferenceCameraModel, ref.camera_params);
  ref.image = exact_capture(scene, tracer, *ref.camera);
  ref.texel_footprint = footprint_at(*ref.camera, bounds.center);
  ref.band_texels = band_texels_for(options.band_width, ref.texel_footprint);
  // Pinhole depth is z along the axis: near the object's centre a jump in z is a jump in distance.
  ref.band = silhouette_band(ref.image, float(options.depth_jump * bounds.radius), ref.band_texels);

  std::vector<glm::dvec3> points(truth.size(), centre);
  for (size_t i = 0; i < truth.size(); ++i)
    if (truth[i].hit()) points[i] = rays.rays[i].origin + truth[i].t * rays.rays[i].direction;
  Visibility seen = visibility_from(tracer, centre, points, kVisibilityEps * bounds.radius);
  ref.first_surface = std::move(seen.first_surface);
  ref.in_band.assign(truth.size(), 0);
  ref.hidden.assign(truth.size(), 0);
  for (size_t i = 0; i < truth.size(); ++i) {
    if (!truth[i].hit()) {
      ref.first_surface[i] = 0.0;  // nothing to see: no distance worth recording
      continue;
    }
    ref.hidden[i] = seen.hidden[i];
    if (const auto ip = ref.camera->project(points[i])) {
      const int x = int(std::floor(ip->pixel.x)), y = int(std::floor(ip->pixel.y));
      if (x >= 0 && y >= 0 && x < ref.image.width && y < ref.image.height)
        ref.in_band[i] = ref.band[size_t(y) * ref.image.width + x];
    }
    ref.band_truth_hits += ref.in_band[i];
    ref.hidden_truth_hits += ref.hidden[i];
  }
  return ref;
}

}  // namespace occam
