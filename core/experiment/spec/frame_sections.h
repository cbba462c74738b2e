#pragma once
// The sections that give a point several frames, as a descriptor spells them: [scene.eye_path]
// (experiment/plan/eye_path.h) and [scene.motion] (experiment/plan/motion.h), each read as keys
// under its prefix, and an eye path's list of positions, given as text or as a TOML array.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "params/param.h"

namespace toml {
inline namespace v3 {
class node;
}  // namespace v3
}  // namespace toml

namespace occam {

inline constexpr const char* kEyePathPrefix = "scene.eye_path.";
inline constexpr const char* kMotionPrefix = "scene.motion.";

// "[x, y, z], [x, y, z], ...": the eyes of a list path.
std::vector<glm::dvec3> parse_eye_positions(const std::string& text, const SourceLocation& where);
// A TOML array of [x, y, z] arrays as that text (how a descriptor may spell `positions`).
std::string eye_positions_text(const toml::node& node, const std::string& file);

}  // namespace occam
