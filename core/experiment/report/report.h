#pragma once
// The report of an experiment folder: report.md and report.html with the results table, the
// error-against-run-time plot (Pareto front marked), per-axis plots and image strips. Plots come
// from experiments/plot_results.py (matplotlib).
#include <filesystem>

namespace occam {

// kPlan: report.md and report.html of the plan the tables cover (results.jsonl), saying how many
// other finished points the folder holds. kAll: report_all.md and report_all.html, every finished
// point of the folder whichever plan it was run with (experiment/run/run_history.h), from the
// points' own files.
enum class ReportScope { kPlan, kAll };

// Returns the path of the Markdown written. Throws an Error if the folder holds no
// results.jsonl or is a store of another schema version (store/store_layout.h).
std::filesystem::path write_report(const std::filesystem::path& dir,
                                   ReportScope scope = ReportScope::kPlan);

}  // namespace occam
