#pragma once
// Exact capture: each texel's ray (Camera::ray) is traced through Embree against the real
// meshes. This is the reference impostor the raster capture is measured against.
#include <vector>

#include "cameras/camera.h"
#include "groundtruth/embree_tracer.h"
#include "impostor/impostor_image.h"
#include "scene/scene.h"

namespace occam {

// The straight pieces of a texel's ray, in order: the camera's own segments, or chords of its
// curve sampled at `curve_samples` depths (geometric spacing), merged while the curve stays
// within `tolerance` of depth from the chord. None for a hole.
std::vector<RaySegment<double>> traceable_pieces(const Camera<double>& camera,
                                                 const glm::dvec2& pixel, int curve_samples,
                                                 double tolerance = 1e-7);

// Straight and piecewise-straight rays are traced exactly, piece by piece. Curved rays are traced
// as chords between `curve_samples` points of the curve, spaced geometrically in depth.
ImpostorImage exact_capture(const Scene& scene, const EmbreeTracer& tracer,
                            const Camera<double>& camera, int curve_samples = 256);

}  // namespace occam
