#pragma once
// Small helpers for error messages: "did you mean 'fov_y_deg'?" and list joining.
#include <string>
#include <vector>

namespace occam {

std::string join(const std::vector<std::string>& items, const std::string& separator);
// " (did you mean 'x'?)" for the closest candidate within a small edit distance, else "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace occam
