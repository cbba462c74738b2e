#include "experiment/budget_report.h"

#include <fmt/format.h>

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
  const std::string policy = text(row, "budget.policy");
  if (policy == "every_k") return "every_k, k = " + number(row, "budget.every_k", "{:.0f}");
  if (policy == "on_error")
    return "on_error, > " + number(row, "budget.on_error_texels", "{:g}") + " texels";
  return policy;
}

}  // namespace

std::string budget_section(const std::vector<nlohmann::json>& rows,
                           const std::filesystem::path& dir) {
  std::string table;
  for (const nlohmann::json& row : rows) {
    if (!row.contains("budget.frames")) continue;
    table += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", text(row, "point"),
        text(row, "param.scene.object"), text(row, "param.scene.motion.kind"),
        text(row, "param.impostor.camera"), policy_label(row),
        number(row, "budget.captures", "{:.0f}") + " / " + number(row, "budget.frames", "{:.0f}"),
        number(row, "budget.capture_ms_per_frame", "{:.2f}"),
        number(row, "budget.coverage_mean", "{:.2f}%", 100.0),
        number(row, "budget.coverage_worst", "{:.2f}%", 100.0),
        number(row, "budget.position_error_mean", "{:.4f}"),
        number(row, "budget.position_error_worst", "{:.4f}"),
        number(row, "budget.exact_ms_per_frame", "{:.2f}"),
        std::filesystem::exists(dir / "sequences" / (text(row, "point") + ".png"))
            ? "[frames](sequences/" + text(row, "point") + ".png)"
            : "");
  }
  if (table.empty()) return "";
  return "\n## Capture budgets\n\n"
         "The object moves over the frames ([scene.motion]); each policy keeps the impostor of "
         "the frame it last captured at and answers the frames after it from there; on_error "
         "captures again when the object's largest motion in the impostor since the last capture "
         "(a few vertices projected by that capture's camera) passes its threshold. Capture "
         "time is wall-clock (culling, subdivision, draw), charged to the frames that capture; "
         "the errors are over all frames, so they include the error built up between captures. "
         "The exact method's time is Embree's BVH rebuild for the moved object plus its trace "
         "of the frame's secondary rays (steady clock). Per-frame numbers: `frames.csv`; each "
         "point's "
         "sequence is an animated PNG of its frames' reflection, ground truth and position "
         "error (0 to 0.05 bounding radii, black where either misses), from the PNGs in "
         "`<point>/frames/`.\n\n" +
         std::string(std::filesystem::exists(dir / "budget.png")
                         ? "![error between captures](budget.png)\n\n"
                         : "") +
         "| point | object | motion | camera | policy | captures / frames | capture ms per frame | "
         "coverage mean | worst | pos. err mean | worst | exact ms per frame (BVH + trace) | "
         "sequence |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n" +
         table;
}

}  // namespace occam
