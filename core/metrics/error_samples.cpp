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

ErrorSummary summarize(const std::vector<double>& errors) {
  if (errors.empty()) return {};
  double sum = 0;
  for (double e : errors) sum += e;
  return {sum / double(errors.size()), quantile(errors, 0.95)};
}

}  // namespace occam
