#pragma once
// The silhouette band of an image: texels near an edge, where an impostor's answer is least sure.
// An edge texel is one whose 4-neighbour differs in coverage, or is covered too but lies more than
// `depth_jump` farther or nearer (a depth discontinuity: one surface in front of another).
#include <cstdint>
#include <vector>

#include "impostor/impostor_image.h"

namespace occam {

// Per texel 1 at an edge, 0 elsewhere; `depth_jump` in the image's depth units.
std::vector<uint8_t> edge_texels(const ImpostorImage& image, float depth_jump);

// Per texel 1 within `half_width` texels (Chebyshev distance) of an edge texel.
std::vector<uint8_t> silhouette_band(const ImpostorImage& image, float depth_jump, int half_width);

}  // namespace occam
