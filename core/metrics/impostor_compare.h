#pragma once
// How well one impostor agrees with a reference impostor of the same camera, texel by texel.
#include <cstddef>
#include <vector>

#include "impostor/impostor_image.h"

namespace occam {

struct ImpostorAgreement {
  size_t texels = 0;
  size_t covered = 0;            // covered in the image under test
  size_t reference_covered = 0;  // covered in the reference
  size_t both_covered = 0;
  size_t same_triangle = 0;       // both covered by the same scene triangle
  double coverage_agreement = 0;  // fraction of texels where coverage matches
  // Relative depth error |d - d_ref| / d_ref over texels covered by the same triangle (the
  // interpolation error) and over all texels covered in both (adds silhouette-edge effects).
  double same_triangle_median = 0, same_triangle_max = 0;
  double both_median = 0, both_p99 = 0, both_max = 0;
  std::vector<float> relative_error;  // per texel; 0 where not covered in both
};

ImpostorAgreement compare(const ImpostorImage& image, const ImpostorImage& reference);

// The q-quantile (0..1) of `values` by nearest rank; 0 for an empty input.
double quantile(std::vector<double> values, double q);

}  // namespace occam
