#include "experiment/report/budget_report.h"

#include <map>

#include <fmt/format.h>

#include "store/columns.h"

namespace occam {
namespace {

std::string number(const nlohmann::json& row, const std::string& key, const char* format,
                   double scale = 1.0) {
  if (!row.contains(key) || !row[key].is_number()) return "n/a";
  return fmt::format(fmt::runtime(format), scale * row[key].get<double>());
}

std::string text(const nlohmann::json& row, const std::string& key) {
  return row.contains(key) && row[key].is_string() ? row[key].get<std::string>() : "";
}

// every_k with its k, on_error with its threshold.
std::string policy_label(const nlohmann::json& row) {
  const std::string policy = text(row, column::kBudgetPolicy.name);
  if (policy == "every_k")
    return "every_k, k = " + number(row, column::kBudgetEveryK.name, "{:.0f}");
  if (policy == "on_error")
    return "on_error, > " + number(row, column::kBudgetOnErrorTexels.name, "{:g}") + " texels";
  return policy;
}

// Policies whose points the results table cannot tell apart hide behind one value: one sentence
// per camera, object and motion whose policies all give the same coverage, band coverage and
// position error there.
std::string same_values_note(const std::vector<nlohmann::json>& rows) {
  std::map<std::string, std::vector<const nlohmann::json*>> by_setting;
  for (const nlohmann::json& row : rows)
    if (row.contains(column::kBudgetFrames.name))
      by_setting[text(row, parameter_column("impostor.camera")) + " on " +
                 text(row, parameter_column("scene.object")) + ", " +
                 text(row, parameter_column("scene.motion.kind")) + " motion"]
          .push_back(&row);
  const auto values = [](const nlohmann::json& row) {
    return number(row, column::kMetricsCoverage.name, "{:.2f}%", 100.0) + ", band " +
           number(row, column::kMetricsBandCoverage.name, "{:.2f}%", 100.0) + ", pos. err " +
           number(row, column::kMetricsPositionErrorAllMean.name, "{:.4f}");
  };
  std::string note;
  for (const auto& [setting, members] : by_setting) {
    if (members.size() < 2) continue;
    bool same = true;
    for (const nlohmann::json* row : members)
      for (const auto& c : {column::kMetricsCoverage.name, column::kMetricsBandCoverage.name,
                            column::kMetricsPositionErrorAllMean.name})
        same =
            same && row->value(c, nlohmann::json()) == members.front()->value(c, nlohmann::json());
    if (!same) continue;
    std::string policies;
    for (const nlohmann::json* row : members)
      policies += (policies.empty() ? "" : "; ") + policy_label(*row);
    note += fmt::format(
        "- {}: the {} policies ({}) give the same coverage, band coverage and "
        "position error in the results table ({}); the columns below, over all "
        "frames, tell them apart.\n",
        setting, members.size(), policies, values(*members.front()));
  }
  return note.empty() ? "" : "Identical values in the results table:\n\n" + note + "\n";
}

}  // namespace

std::string budget_section(const std::vector<nlohmann::json>& rows,
                           const std::filesystem::path& dir) {
  std::string table;
  for (const nlohmann::json& row : rows) {
    if (!row.contains(column::kBudgetFrames.name)) continue;
    table += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
        text(row, column::kPoint.name), text(row, parameter_column("scene.object")),
        text(row, parameter_column("scene.motion.kind")),
        text(row, parameter_column("impostor.camera")), policy_label(row),
        number(row, column::kBudgetCaptures.name, "{:.0f}") + " / " +
            number(row, column::kBudgetFrames.name, "{:.0f}"),
        number(row, column::kBudgetCaptureMsPerFrame.name, "{:.2f}"),
        number(row, column::kBudgetCoverageMean.name, "{:.2f}%", 100.0),
        number(row, column::kBudgetCoverageWorst.name, "{:.2f}%", 100.0),
        number(row, column::kBudgetPositionErrorAllMean.name, "{:.4f}"),
        number(row, column::kBudgetPositionErrorAllWorst.name, "{:.4f}"),
        number(row, column::kBudgetExactMsPerFrame.name, "{:.2f}"),
        std::filesystem::exists(dir / "sequences" / (text(row, column::kPoint.name) + ".png"))
            ? "![frames](sequences/" + text(row, column::kPoint.name) + ".png)"
            : "");
  }
  if (table.empty()) return "";
  return "\n## Capture budgets\n\n"
         "The object moves over the frames ([scene.motion]); each policy keeps the impostor of "
         "the frame it last captured at and answers the frames after it from there; on_error "
         "captures again when the object's largest motion in the impostor since the last capture "
         "(a few vertices projected by that capture's camera) passes its threshold. Capture "
         "time is wall-clock (culling, subdivision, draw), charged to the frames that capture; "
         "the errors are over all frames and all their truth hits (a miss scoring one bounding "
         "radius), so they include the error built up between captures. "
         "The exact method's time is Embree's BVH rebuild for the moved object plus its trace "
         "of the frame's secondary rays (steady clock). Per-frame numbers: `frames.csv`; each "
         "point's "
         "sequence is an animated PNG of its frames' reflection, ground truth and position "
         "error (0 to 0.05 bounding radii, black where either misses), from the PNGs in "
         "`<point>/frames/`.\n\n" +
         std::string(std::filesystem::exists(dir / "budget.png")
                         ? "![error between captures](budget.png)\n\n"
                         : "") +
         same_values_note(rows) +
         "| point | object | motion | camera | policy | captures / frames | capture ms per frame | "
         "coverage mean | worst | pos. err (all rays) mean | worst | exact ms per frame (BVH + "
         "trace) | "
         "sequence |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n" +
         table;
}

}  // namespace occam
