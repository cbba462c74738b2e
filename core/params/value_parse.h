#pragma once
// Values from text and from TOML, with their locations.
#include <string>
#include <vector>

#include "params/param.h"

namespace toml {
inline namespace v3 {
class node;
}  // namespace v3
}  // namespace toml

namespace occam {

// "true" / "false", an integer, a number, "[x, y, z]", or else the text itself as a string.
ParamValue parse_value_text(const std::string& text);

// "key=value" from a --set flag; throws an Error naming the flag when there is no '='.
std::pair<std::string, ParamValue> parse_assignment(const std::string& text,
                                                    const std::string& flag);
// Every --set of a command, in order, keys as given. A key given twice is refused, naming both
// assignments: which one was meant cannot be known, and a descriptor (TOML) refuses a key given
// twice as well. `canonical` maps the spellings of one key to one (a descriptor's keys:
// canonical_key, experiment/spec/descriptor.h); without it a key is its spelling.
std::vector<std::pair<std::string, ParamValue>> parse_assignments(
    const std::vector<std::string>& texts, const std::string& flag,
    std::string (*canonical)(const std::string&) = nullptr);

SourceLocation location_of(const toml::node& node, const std::string& file);
// A TOML value as a ParamValue; arrays of 3 numbers become vec3. Other shapes are errors.
ParamValue value_from_toml(const toml::node& node, const std::string& file, const std::string& key);

}  // namespace occam
