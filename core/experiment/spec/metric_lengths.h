#pragma once
// [metrics]'s lengths in world units (docs/metrics.md): the band's half width and the hit
// tolerance, each given in bounding radii (one length per scene) or in texels of the point's
// impostor resolution (a length that halves as the resolution doubles).
#include <glm/glm.hpp>

#include "experiment/spec/point_settings.h"
#include "math/bounds.h"
#include "metrics/reference_set.h"

namespace occam {

// `value` in `unit`: times the bounding radius, or times the texel footprint of the reference's
// pinhole fitted at `impostor_resolution`.
double metric_length_world(double value, LengthUnit unit, const glm::dvec3& centre,
                           const BoundingSphere& bounds, int impostor_resolution);

// The reference these settings ask for, at the impostor centre `centre`.
ReferenceOptions reference_options(const MetricsSettings& m, const glm::dvec3& centre,
                                   const BoundingSphere& bounds, int impostor_resolution);

// metrics.hit_tolerance in world units, against `reference`'s centre and bounds.
double hit_tolerance_world(const MetricsSettings& m, const ReferenceSet& reference,
                           int impostor_resolution);

}  // namespace occam
