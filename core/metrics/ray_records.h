#pragma once
// Per-ray results beside metrics.json, for readers without occam (tests/metrics_crosscheck.py):
// rays.npy, one record per secondary ray, and reference.npy, one record per reference texel.
#include <filesystem>
#include <span>
#include <vector>

#include "intersect/method.h"
#include "metrics/reference_set.h"

namespace occam {

// rays.npy fields: truth_hit, truth_x/y/z, method_hit, method_x/y/z (0 where no hit), in_band,
// hidden, first_surface (distance from the centre to the first surface toward the truth point).
// reference.npy fields: covered, depth (row-major from the top, reference.width per row).
void write_ray_records(const std::filesystem::path& dir, const SecondaryRays& rays,
                       std::span<const Hit> truth, std::span<const RayOutcome> outcomes,
                       const ReferenceSet& reference);

}  // namespace occam
