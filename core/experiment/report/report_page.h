#pragma once
// A report's Markdown as a whole HTML page: rendered by md4c (io/markdown_html.h), with a style
// sheet and a small script of ours that sorts a table by the column whose head is clicked, numbers
// as numbers. The page needs nothing outside its folder.
#include <filesystem>
#include <set>
#include <string>
#include <string_view>

namespace occam {

// The page: <!doctype html>, <title>, style, the rendered body and the sorting script. Links to
// one of `html_twins` (e.g. "metrics.md") point at the .html beside it (markdown_to_html).
std::string html_page(std::string_view title, std::string_view markdown,
                      const std::set<std::string>& html_twins);

// Writes html_page(...) atomically to `file`.
void write_html_page(const std::filesystem::path& file, std::string_view title,
                     std::string_view markdown, const std::set<std::string>& html_twins);

}  // namespace occam
