#pragma once
// The precision table sampled over each camera's parameter space, not only at its own points:
// for every registered camera and parameter set, random placements (1.06 to 30 bounding radii
// from any side), fields of view, aspect ratios, principal points, resolutions and the camera's
// own parameters where it has them (a SPOC's pole), each measured on world points in regions
// (the view, near the eye, beside the pole, beside a seam or a bend plane) and reported by band
// of each region. Fixed seeds; docs/precision.md prints it (experiments/precision.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "cameras/registry.h"

namespace occam {

struct SweepOptions {
  size_t parameter_sets = 120;  // random placements per camera and parameter set
  size_t points = 400;          // world points per placement and band
  uint64_t seed = 4111;
};

// The regions, as the tables name them. The view's are "view: " and the quantity banded.
inline constexpr const char* kNearEye = "near the eye (depth / eye distance)";
inline constexpr const char* kPole = "beside the pole (px)";
// In units of |D| float_resolution_px / pixel budget (precision/sample_points.h).
inline constexpr const char* kPoleThresholds = "beside the pole (pole thresholds)";
inline constexpr const char* kSeam = "beside a seam (px)";
inline constexpr const char* kSeamResolutions = "beside a seam (float resolutions)";
inline constexpr const char* kPlane = "beside a bend plane (depth)";
inline constexpr const char* kOffset = "offset, not rebased";

struct Quantiles {
  double p50 = 0, p99 = 0, max = 0;
};

// One band of one region of a camera's sampled space (a field-of-view band of the view, a
// distance from the pole, ...), pooled over the placements that fall in it.
struct SweepBand {
  std::string camera, parameter_set, region, band;
  size_t placements = 0;  // built and measured in the band
  size_t over = 0;        // of those, over the float32 budget (docs/precision.md)
  bool over_pixel = false, over_depth = false, over_position = false;  // in which, any of them
  // Of those over, the ones whose points float cannot resolve to the budget: the p99 of their
  // float resolution (float_resolution_px, or its share of the distance from the eye for depths
  // and positions) is over a quarter of the budget of each quantity over, or, beside a seam,
  // over a tenth of the offset.
  size_t over_unresolved = 0;
  size_t refused = 0;  // placements the camera refused to build (in every band of a region)
  size_t points = 0, domain_disagreements = 0, non_finite = 0;
  Quantiles pixel, depth, position;
};

std::vector<SweepBand> measure_sampled_sweep(const SweepOptions& options);

// The limit a band falls under where it goes over budget (a name sweep_findings explains), or
// empty: then float32 must be within budget there (tests/precision_sweep_test.cpp).
std::string sweep_limit(const SweepBand& band, const std::vector<SweepBand>& all);
// Every limit sweep_limit names, each with its cause.
std::vector<std::pair<std::string, std::string>> sweep_limits();
// What the sweep says, as text: per limit, the bands over budget with their worst numbers.
std::string sweep_findings(const std::vector<SweepBand>& bands);

std::string sweep_markdown(const std::vector<SweepBand>& bands);
std::string sweep_csv(const std::vector<SweepBand>& bands);

}  // namespace occam
