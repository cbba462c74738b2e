#pragma once
// The report's section on error against eye angle (experiment/plan/eye_path.h): per point of an eye
// path, its coverage at the placement eye and the angles at which it first falls 1 and 5 points
// below it, beside the chart experiments/plot_results.py draws from frames.jsonl.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace occam {

// Markdown, or "" when no row of results.jsonl has an eye path.
std::string eye_angle_section(const std::vector<nlohmann::json>& rows,
                              const std::filesystem::path& dir);

}  // namespace occam
