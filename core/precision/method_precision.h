#pragma once
// What float32 arithmetic costs each search method: one exactly captured impostor, the same rays,
// the search run in float and in double over the same stored (float) depths, and their answers
// compared. Every registered camera and parameter set, every method it supports.
#include <cstdint>
#include <string>
#include <vector>

#include "precision/float_precision.h"

namespace occam {

struct MethodPrecision {
  size_t rays = 0;
  size_t hits_float = 0, hits_double = 0;
  size_t hit_disagreements = 0;  // one precision hits, the other does not
  size_t non_finite = 0;         // NaN or Inf in a float answer's t or position: must stay 0
  // |position_f - position_d| over rays both hit, in texel footprints (the impostor's pixel at
  // the object's centre), and where the worst one entered the impostor.
  WorstError position;
  double position_p99 = 0;
};

struct MethodPrecisionRow {
  std::string camera, parameter_set, method, axis, value;
  MethodPrecision result;
};

// What the table sweeps: aimed rays at an occluding pair of spheres at each resolution, and rays
// grazing a sphere at each angle on an impostor of `grazing_resolution`.
struct MethodTableOptions {
  size_t rays = 4000;  // a case
  std::vector<int> resolutions{64, 256, 512};
  std::vector<double> grazing_angles{1e-2, 1e-4, 1e-6};
  int grazing_resolution = 256;
  uint64_t seed = 12111;
};
std::vector<MethodPrecisionRow> measure_method_precision_table(const MethodTableOptions& options);

// Float32's budget for a method: hit positions within 1e-2 texel footprints of the double
// search's at p99, and nothing non-finite.
inline constexpr double kMethodPositionBudgetTexels = 1e-2;

// Per method, over every camera and case: the worst p99 and maximum, the hit disagreements,
// and what the outliers are.
std::string method_precision_findings(const std::vector<MethodPrecisionRow>& rows);
std::string method_precision_markdown(const std::vector<MethodPrecisionRow>& rows);
std::string method_precision_csv(const std::vector<MethodPrecisionRow>& rows);

}  // namespace occam
