#include "experiment/report/eye_angle_report.h"

#include <fmt/format.h>

#include "store/columns.h"

namespace occam {
namespace {

std::string text(const nlohmann::json& row, const std::string& key) {
  if (!row.contains(key) || !row[key].is_string()) return "";
  return row[key].get<std::string>();
}

std::string number(const nlohmann::json& row, const std::string& key, const char* format) {
  if (!row.contains(key) || !row[key].is_number()) return "";
  return fmt::format(fmt::runtime(format), row[key].get<double>());
}

// The angle a curve first drops by, or "none up to <max>°" when it never does.
std::string drop(const nlohmann::json& row, const std::string& key) {
  if (!row.contains(column::kViewCoverageAtPlacement.name)) return "n/a";  // no ground-truth hits
  if (row.contains(key) && row[key].is_number())
    return fmt::format("{:.1f}°", row[key].get<double>());
  return fmt::format("none up to {}°", number(row, column::kViewMaxAngleDeg.name, "{:.0f}"));
}

}  // namespace

std::string eye_angle_section(const std::vector<nlohmann::json>& rows,
                              const std::filesystem::path& dir) {
  std::string table;
  for (const nlohmann::json& row : rows) {
    if (!row.contains(column::kViewFrames.name)) continue;
    table += fmt::format(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", text(row, column::kPoint.name),
        text(row, parameter_column("scene.object")), text(row, parameter_column("impostor.camera")),
        text(row, parameter_column("intersect.method")),
        number(row, column::kViewFrames.name, "{:.0f}"),
        number(row, column::kViewMaxAngleDeg.name, "{:.1f}°"),
        row.contains(column::kViewCoverageAtPlacement.name)
            ? fmt::format("{:.2f}%",
                          100.0 * row[column::kViewCoverageAtPlacement.name].get<double>())
            : "n/a",
        drop(row, column::kViewCoverageDrop1ptDeg.name),
        drop(row, column::kViewCoverageDrop5ptDeg.name),
        row.contains(column::kViewCoverageMin.name) &&
                row[column::kViewCoverageMin.name].is_number()
            ? fmt::format("{:.2f}%", 100.0 * row[column::kViewCoverageMin.name].get<double>())
            : "n/a");
  }
  if (table.empty()) return "";
  std::string md =
      "\n## Error against eye angle\n\n"
      "Each point's impostor is placed and captured once, for scene.eye; every frame of its eye "
      "path is scored on that capture with its own rays, ground truth and reference. The angle "
      "is taken at the impostor centre (the reflector centre) between the frame's eye and "
      "scene.eye. Per-frame numbers: `frames.csv`.\n\n";
  if (std::filesystem::exists(dir / "eye_angle.png"))
    md += "![error against eye angle](eye_angle.png)\n\n";
  md +=
      "| point | object | camera | method | frames | largest angle | coverage at scene.eye | "
      "first 1 point lost at | first 5 points lost at | lowest coverage |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  return md + table +
         "\nA drop angle is interpolated linearly between the two frames around the crossing.\n";
}

}  // namespace occam
