#pragma once
// Per-ray results beside metrics.json, for readers without occam (tests/metrics_crosscheck.py):
// rays.npy, one record per secondary ray, and reference.npy, one record per reference texel.
#include <filesystem>
#include <span>
#include <vector>

#include "intersect/method.h"
#include "metrics/hidden_credit.h"
#include "metrics/reference_set.h"

namespace occam {

// rays.npy fields: pixel (uint32, the eye pixel, row-major), truth_hit (bool), truth_x/y/z,
// truth_object (uint32, object index + 1, 0 where no hit), method_hit (bool), method_x/y/z (0
// where no hit), method_object (as truth_object: MethodMetrics::hit_object), in_band (bool),
// hidden (bool), first_surface (distance from the centre to the first surface toward the truth
// point), answer_first_surface, answer_hidden (bool) and same_surface (bool)
// (metrics/hidden_credit.h); the other numbers float64.
// reference.npy fields: covered (bool), depth (float64), row-major from the top, reference.width
// per row (docs/store.md).
void write_ray_records(const std::filesystem::path& dir, const SecondaryRays& rays,
                       std::span<const Hit> truth, std::span<const RayOutcome> outcomes,
                       std::span<const uint32_t> method_object, const ReferenceSet& reference,
                       const HiddenCredit& credit);

}  // namespace occam
