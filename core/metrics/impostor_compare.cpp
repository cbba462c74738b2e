#include "metrics/impostor_compare.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace occam {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const size_t k =
      std::min(v.size() - 1, size_t(std::ceil(q * double(v.size()))) - (q > 0 ? 1 : 0));
  std::nth_element(v.begin(), v.begin() + ptrdiff_t(k), v.end());
  return v[k];
}

ImpostorAgreement compare(const ImpostorImage& image, const ImpostorImage& reference) {
  if (image.width != reference.width || image.height != reference.height)
    throw Error("compare: impostors differ in size");
  ImpostorAgreement a;
  a.texels = image.size();
  a.relative_error.assign(a.texels, 0.0f);
  std::vector<double> same, both;
  size_t agree = 0;
  for (size_t i = 0; i < a.texels; ++i) {
    const bool c = image.covered(i), r = reference.covered(i);
    a.covered += c;
    a.reference_covered += r;
    agree += c == r;
    if (!(c && r)) continue;
    ++a.both_covered;
    const double err = std::abs(double(image.depth[i]) - reference.depth[i]) /
                       std::max(1e-30, double(reference.depth[i]));
    a.relative_error[i] = float(err);
    both.push_back(err);
    if (image.triangle[i] == reference.triangle[i]) {
      ++a.same_triangle;
      same.push_back(err);
    }
  }
  a.coverage_agreement = a.texels ? double(agree) / double(a.texels) : 1.0;
  a.same_triangle_median = quantile(same, 0.5);
  a.same_triangle_max = same.empty() ? 0.0 : *std::max_element(same.begin(), same.end());
  a.both_median = quantile(both, 0.5);
  a.both_p99 = quantile(both, 0.99);
  a.both_max = both.empty() ? 0.0 : *std::max_element(both.begin(), both.end());
  return a;
}

}  // namespace occam
