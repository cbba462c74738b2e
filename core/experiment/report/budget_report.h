#pragma once
// The report's section on capture budgets ([scene.motion] with [impostor] capture_policy): per
// point, its policy, the captures it made and their time per frame, the error between captures
// (coverage and position error, mean and worst over the frames) and, beside it, the exact
// method's time per frame (Embree BVH rebuild and trace); policies the results table gives the
// same values are named in words.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace occam {

// Markdown, or "" when no row of results.jsonl has a moving object.
std::string budget_section(const std::vector<nlohmann::json>& rows,
                           const std::filesystem::path& dir);

}  // namespace occam
