#include "metrics/error_samples.h"

#include <algorithm>

#include "metrics/impostor_compare.h"

namespace occam {

void ErrorSamples::hit(double error, double penalty) {
  hits.push_back(error);
  all.push_back(std::min(error, penalty));
}

void ErrorSamples::miss(double penalty) {
  all.push_back(penalty);
}

std::optional<double> mean_of(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  double sum = 0;
  for (double v : values) sum += v;
  return sum / double(values.size());
}

ErrorSummary summarize(const std::vector<double>& errors) {
  if (errors.empty()) return {};
  return {mean_of(errors), quantile(errors, 0.95)};
}

}  // namespace occam
