#include "experiment/report.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiment/budget_report.h"
#include "experiment/eye_angle_report.h"
#include "io/atomic_file.h"
#include "util/error.h"

namespace occam {
namespace {

std::string python() {
  // Debian's interpreter carries python3-matplotlib; another python3 on PATH may not.
  if (std::filesystem::exists("/usr/bin/python3")) return "/usr/bin/python3";
  return "python3";
}

std::string cell(const nlohmann::json& row, const std::string& key, const char* format = "{:.4f}") {
  if (!row.contains(key) || row[key].is_null()) return "";
  const nlohmann::json& v = row[key];
  if (v.is_number_float()) return fmt::format(fmt::runtime(format), v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::string percent(const nlohmann::json& row, const std::string& key) {
  if (row.contains(key) && row[key].is_null()) return "n/a";  // a share of nothing
  if (!row.contains(key) || !row[key].is_number()) return "";
  return fmt::format("{:.2f}%", 100.0 * row[key].get<double>());
}

// "97.12% (1234/1270)": a share with the counts it was taken over.
std::string counted(const nlohmann::json& row, const std::string& share, const std::string& count,
                    const std::string& denominator) {
  const std::string p = percent(row, "metrics." + share);
  if (!row.contains("metrics." + count) || !row.contains("metrics." + denominator)) return p;
  return fmt::format("{} ({}/{})", p, cell(row, "metrics." + count),
                     cell(row, "metrics." + denominator));
}

}  // namespace

std::filesystem::path write_report(const std::filesystem::path& dir) {
  std::ifstream in(dir / "results.jsonl");
  if (!in)
    throw Error(SourceLocation{(dir / "results.jsonl").string()},
                "no results here: run the experiment first");
  std::vector<nlohmann::json> rows;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) rows.push_back(nlohmann::json::parse(line));
  nlohmann::json manifest;
  if (std::ifstream m(dir / "manifest.json"); m) manifest = nlohmann::json::parse(m);

  // The parameters that vary are the ones worth a column.
  // (at least two distinct values among the rows that have the key).
  std::map<std::string, std::set<std::string>> seen_values;
  for (const auto& row : rows)
    for (auto it = row.begin(); it != row.end(); ++it)
      if (it.key().rfind("param.", 0) == 0) seen_values[it.key()].insert(it->dump());
  std::set<std::string> varying;
  for (const auto& [key, values] : seen_values)
    if (values.size() > 1) varying.insert(key);

  const std::string plot_command = fmt::format("'{}' '{}/experiments/plot_results.py' '{}' 2>&1",
                                               python(), OCCAM_SOURCE_DIR, dir.string());
  const int plot_status = std::system(plot_command.c_str());

  std::string md = fmt::format("# {}\n\n", manifest.value("experiment", dir.filename().string()));
  md += fmt::format("Code `{}`, Vulkan device `{}`, {}.\n\n", manifest.value("code_version", "?"),
                    manifest.value("vulkan_device", "?"), manifest.value("machine", "?"));
  if (manifest.contains("stage_runs")) {
    md += "Stages run by the last `occam run`:";
    for (auto it = manifest["stage_runs"].begin(); it != manifest["stage_runs"].end(); ++it)
      md += fmt::format(" {} {},", it.key(), it->get<size_t>());
    md.back() = '.';
    md += fmt::format(" Points: {} computed, {} already finished, {} failed.\n\n",
                      manifest.value("computed", 0), manifest.value("skipped", 0),
                      manifest.value("failed", 0));
  }
  md += "## Error against run time\n\n![error against run time](error_vs_time.png)\n\n";
  for (const std::string& key : varying) {
    // experiments/plot_results.py names it so.
    std::string file = "axis_" + key.substr(6) + ".png";
    std::replace(file.begin(), file.end() - 4, '.', '_');
    if (std::filesystem::exists(dir / file)) md += fmt::format("![{}]({})\n", key.substr(6), file);
  }
  if (plot_status != 0)
    md += "\n(plots: experiments/plot_results.py failed; is python3-matplotlib installed?)\n";

  // Each measure's header links to its definition; the folder may be anywhere.
  std::error_code ec;
  std::filesystem::path docs = std::filesystem::path(OCCAM_SOURCE_DIR) / "docs" / "metrics.md";
  if (const auto rel = std::filesystem::relative(docs, std::filesystem::absolute(dir), ec);
      !ec && !rel.empty())
    docs = rel;
  const auto defined = [&](const char* title, const char* anchor) {
    return fmt::format("[{}]({}#{})", title, docs.string(), anchor);
  };
  md += "\n## Results\n\n| point | status |";
  for (const std::string& key : varying) md += " " + key.substr(6) + " |";
  const std::pair<const char*, const char*> headers[] = {
      {"coverage", "coverage"},
      {"hit rate", "hit-rate"},
      {"band", "band-coverage"},
      {"hidden", "hidden-coverage"},
      {"false hits", "false-hit-rate"},
      {"wrong surface", "wrong-surface-rate"},
      {"pos. err", "position-error"},
      {"PSNR dB", "image-psnr"},
      {"steps", "steps"},
      {"cells", "cells"},
      {"ns/ray", "time-per-ray"},
      {"capture ms", "capture-time"},
      {"silhouette samples (useful)", "silhouette-samples"},
      {"resolution lost", "resolution-lost"},
      {"raster vs exact: coverage, depth p99", "raster-against-exact"}};
  for (const auto& [title, anchor] : headers) md += " " + defined(title, anchor) + " |";
  md += "\n|";
  for (size_t i = 0; i < 2 + std::size(headers) + varying.size(); ++i) md += "---|";
  md += "\n";
  for (const auto& row : rows) {
    // A point whose reflector shows the eye nothing of the object measured nothing: say so.
    const bool no_truth = row.contains("metrics.truth_hits") && row["metrics.truth_hits"] == 0;
    md += fmt::format("| {} | {} |", cell(row, "point"),
                      no_truth ? "ok, no ground-truth hits" : cell(row, "status"));
    for (const std::string& key : varying) md += " " + cell(row, key, "{:.4g}") + " |";
    const std::string sil = row.contains("capture.silhouette_samples")
                                ? fmt::format("{} ({})", cell(row, "capture.silhouette_samples"),
                                              cell(row, "capture.silhouette_samples_useful"))
                                : "";
    const std::string raster =
        row.contains("capture.raster_coverage_agreement")
            ? fmt::format("{}, {}", percent(row, "capture.raster_coverage_agreement"),
                          cell(row, "capture.raster_depth_error_p99", "{:.1e}"))
            : "";
    md += fmt::format(
        " {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
        counted(row, "coverage", "covered", "truth_hits"),
        counted(row, "hit_rate", "both_hit", "truth_hits"),
        counted(row, "band_coverage", "band_covered", "band_truth_hits"),
        counted(row, "hidden_coverage", "hidden_covered", "hidden_truth_hits"),
        counted(row, "false_hit_rate", "false_hits", "hits"),
        counted(row, "wrong_surface_rate", "wrong_surfaces", "both_hit"),
        cell(row, "metrics.position_error_mean"),
        no_truth ? "n/a" : cell(row, "metrics.image_psnr_db", "{:.1f}"),
        cell(row, "metrics.steps_mean", "{:.1f}"), cell(row, "metrics.cells_mean", "{:.1f}"),
        cell(row, "metrics.ns_per_ray", "{:.1f}"), cell(row, "capture.capture_wall_ms", "{:.1f}"),
        sil, percent(row, "capture.resolution_lost"), raster);
  }
  md += fmt::format(
      "\nEach share is followed by its count over its denominator; band and hidden come from one "
      "reference per scene (the pinhole at the impostor centre), the same for every row of that "
      "scene. Definitions: [{}]({}). All numbers: `results.csv`, `results.jsonl`.\n",
      "docs/metrics.md", docs.string());

  md += eye_angle_section(rows, dir);
  md += budget_section(rows, dir);
  md +=
      "\n## Images (reflection, ground truth, position error)\n\n| point | reflection | truth | "
      "error |\n|---|---|---|---|\n";
  size_t shown = 0;
  for (const auto& row : rows) {
    const std::string id = cell(row, "point");
    if (!std::filesystem::exists(dir / id / "reflection.png") || ++shown > 16) continue;
    md += fmt::format(
        "| {0} | ![]({0}/reflection.png) | ![]({0}/truth.png) | ![]({0}/error.png) |\n", id);
  }
  write_text_atomically(dir / "report.md", md);

  // The same content as a page: the table and images as HTML, without a Markdown dependency.
  std::string html =
      "<!doctype html><meta charset=utf-8><title>occam "
      "report</title><style>body{font-family:sans-serif}"
      "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px}</style>\n";
  bool in_table = false;
  std::istringstream lines(md);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("|---", 0) == 0) continue;
    if (line.rfind("| ", 0) == 0) {
      if (!in_table) html += "<table>\n";
      in_table = true;
      html += "<tr>";
      size_t start = 2;
      for (size_t bar; (bar = line.find(" |", start)) != std::string::npos; start = bar + 3) {
        std::string c = line.substr(start, bar - start);
        if (c.rfind("![](", 0) == 0)
          c = "<img src=\"" + c.substr(4, c.size() - 5) + "\" width=160>";
        html += "<td>" + c + "</td>";
      }
      html += "</tr>\n";
      continue;
    }
    if (in_table) html += "</table>\n";
    in_table = false;
    if (line.rfind("# ", 0) == 0)
      html += "<h1>" + line.substr(2) + "</h1>\n";
    else if (line.rfind("## ", 0) == 0)
      html += "<h2>" + line.substr(3) + "</h2>\n";
    else if (line.rfind("![", 0) == 0)
      html += "<img src=\"" + line.substr(line.find('(') + 1, line.find(')') - line.find('(') - 1) +
              "\">\n";
    else if (!line.empty())
      html += "<p>" + line + "</p>\n";
  }
  if (in_table) html += "</table>\n";
  write_text_atomically(dir / "report.html", html);
  return dir / "report.md";
}

}  // namespace occam
