#pragma once
// One error measure's per-ray values, twice: over the rays the truth and the method both hit,
// and over every ray the truth hits, a miss scoring the measure's penalty and a hit at most it
// (metrics/miss_penalty.h). Summaries of no rays are undefined, not 0: no ray was answered.
#include <optional>
#include <vector>

namespace occam {

struct ErrorSamples {
  std::vector<double> hits, all;

  void hit(double error, double penalty);  // a ray both hit
  void miss(double penalty);               // a ray the truth hits and the method misses
};

struct ErrorSummary {
  std::optional<double> mean, p95;
};

// Mean, summed in order; undefined for no values.
std::optional<double> mean_of(const std::vector<double>& values);
// mean_of and the 95th percentile (metrics/impostor_compare.h's quantile).
ErrorSummary summarize(const std::vector<double>& errors);

}  // namespace occam
