#pragma once
// The report of an experiment folder: report.md and report.html with the results table, the
// error-against-run-time plot (Pareto front marked), per-axis plots and image strips. Plots come
// from experiments/plot_results.py (matplotlib).
#include <filesystem>

namespace occam {

// Returns the path of report.md. Throws an Error if the folder holds no results.jsonl or is a
// store of another schema version (store/store_layout.h).
std::filesystem::path write_report(const std::filesystem::path& dir);

}  // namespace occam
