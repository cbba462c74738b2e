#pragma once
// The report's first section: per scene, which camera answered more of the rays near silhouettes
// (band coverage) and of the points hidden from a pinhole at the impostor centre (hidden
// coverage), by how much and with the counts, and the images of the two points compared side by
// side. The premise of a non-pinhole impostor, stated where it holds and where it does not.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace occam {

// Markdown, or "" when no scene has points of two impostor cameras to compare. Each camera of a
// scene is represented by its point of highest band coverage (then hidden coverage), whatever
// its method; the environment map, which stores no depth impostor, takes no part.
std::string camera_verdict_section(const std::vector<nlohmann::json>& rows,
                                   const std::filesystem::path& dir);

}  // namespace occam
