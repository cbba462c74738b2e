#include "experiment/spec/metric_lengths.h"

namespace occam {

double metric_length_world(double value, LengthUnit unit, const glm::dvec3& centre,
                           const BoundingSphere& bounds, int impostor_resolution) {
  if (unit == LengthUnit::kBoundingRadii) return value * bounds.radius;
  return value * pinhole_texel_footprint(centre, bounds, impostor_resolution);
}

ReferenceOptions reference_options(const MetricsSettings& m, const glm::dvec3& centre,
                                   const BoundingSphere& bounds, int impostor_resolution) {
  ReferenceOptions options;
  options.resolution = m.reference_resolution;
  options.band_width =
      metric_length_world(m.band_width, m.band_unit, centre, bounds, impostor_resolution);
  options.depth_jump = m.band_depth_jump;
  options.truth_triangles = m.truth == Truth::kEmbree;
  return options;
}

double hit_tolerance_world(const MetricsSettings& m, const ReferenceSet& reference,
                           int impostor_resolution) {
  return metric_length_world(m.hit_tolerance, m.hit_tolerance_unit, reference.centre,
                             reference.bounds, impostor_resolution);
}

}  // namespace occam
