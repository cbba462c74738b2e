#pragma once
// The definitions a report links to, carried in its own folder: docs/metrics.md and docs/store.md
// (which metrics.md links to) are copied from the run-time data folder (util/runtime_files.h)
// beside the report and rendered as metrics.html and store.html, so a results folder copied or
// shared elsewhere keeps every link of its report.
#include <filesystem>
#include <set>
#include <string>

namespace occam {

// The pages, by the names they have in docs/ and in the results folder.
inline constexpr const char* kDefinitionPages[] = {"metrics.md", "store.md"};

struct CarriedDefinitions {
  std::set<std::string> pages;  // the Markdown pages now in the folder: all of them or none
  std::string missing;          // when none: why (the page that was not found), for the report
};

// Copies every page of kDefinitionPages into `dir` and writes its .html beside it. Carries none
// when one of them cannot be read, so no carried page links to one that is not there.
CarriedDefinitions carry_definitions(const std::filesystem::path& dir);

}  // namespace occam
