#pragma once
// Small text helpers for messages and parsing: "did you mean 'fov_y_deg'?", list joining,
// trimming.
#include <string>
#include <vector>

namespace occam {

std::string join(const std::vector<std::string>& items, const std::string& separator);
// Without leading and trailing spaces, tabs and line breaks.
std::string trim(const std::string& text);
// The text with ASCII letters in lower case.
std::string lowercase(std::string text);
// The text in double quotes for a message: control characters escaped (\t, \n, \xNN) and
// anything past `max_chars` cut with "..." and the full length, so one line stays one line.
std::string quoted(const std::string& text, size_t max_chars = 80);
// The closest candidate within a small edit distance, else "".
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);
// " (did you mean 'x'?)" for closest_name's candidate, else "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace occam
