#pragma once
// The Python scripts that draw a report's plots (experiments/plot_results.py, plot_score.py),
// run from the run-time data folder (util/runtime_files.h) on a results folder.
#include <filesystem>
#include <string>

namespace occam {

// Runs experiments/<script> on `folder`, its output on stdout after what was printed before;
// true when it exits 0; false, with the reason on stderr, when the data folder lacks the script.
bool run_plot_script(const std::string& script, const std::filesystem::path& folder);

}  // namespace occam
