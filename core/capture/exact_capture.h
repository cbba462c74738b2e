#pragma once
// Exact capture: each texel's ray (Camera::ray) is traced through Embree against the real
// meshes. This is the reference impostor the raster capture is measured against.
#include "cameras/camera.h"
#include "groundtruth/embree_tracer.h"
#include "impostor/impostor_image.h"
#include "scene/scene.h"

namespace occam {

// Straight and piecewise-straight rays are traced exactly, piece by piece. Curved rays are traced
// as chords between `curve_samples` points of the curve, spaced geometrically in depth.
ImpostorImage exact_capture(const Scene& scene, const EmbreeTracer& tracer,
                            const Camera<double>& camera, int curve_samples = 256);

}  // namespace occam
