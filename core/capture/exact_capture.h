#pragma once
// Exact capture: each texel's ray (Camera::ray) is traced through Embree against the real
// meshes. This is the reference impostor the raster capture is measured against.
#include "cameras/camera.h"
#include "groundtruth/embree_tracer.h"
#include "impostor/impostor_image.h"
#include "scene/scene.h"

namespace occam {

// Straight and piecewise-straight rays are traced exactly, piece by piece. Curved rays are traced
// as chords of the polyline through `curve_samples` + 1 points of the curve, spaced geometrically
// in depth, within 1e-7 of depth (capture/ray_chords.h), up to the first hit; stretches whose
// bound meets no triangle (groundtruth/occupancy_grid.h) are passed over untraced.
ImpostorImage exact_capture(const Scene& scene, const EmbreeTracer& tracer,
                            const Camera<double>& camera, int curve_samples = 256);

}  // namespace occam
