#include "experiment/report/report.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiment/report/budget_report.h"
#include "experiment/report/camera_verdict.h"
#include "experiment/report/eye_angle_report.h"
#include "experiment/report/plot_script.h"
#include "experiment/report/report_definitions.h"
#include "experiment/report/report_page.h"
#include "experiment/run/result_table.h"
#include "experiment/run/run_history.h"
#include "io/atomic_file.h"
#include "io/markdown_html.h"
#include "store/columns.h"
#include "store/store_layout.h"
#include "util/error.h"

namespace occam {
namespace {

// A measure's column of the results table: its head, the heading of docs/metrics.md that defines
// it, and that definition in one line (the head's tooltip; no '"' or '|', it sits in a link title
// in a table).
struct ResultColumn {
  const char* title;
  const char* heading;
  const char* definition;
};

constexpr ResultColumn kResultColumns[] = {
    {"coverage", "coverage",
     "share of the ground-truth hits the method answers within the hit tolerance"},
    {"hit rate", "hit rate", "share of the ground-truth hits the method hits anywhere"},
    {"band", "band coverage", "coverage of the truth hits in the reference's silhouette band"},
    {"hidden", "hidden coverage",
     "coverage of the truth hits hidden from a pinhole at the impostor centre, by answers behind "
     "the occluder too"},
    {"false hits", "false hit rate", "share of the rays the truth misses that the method hits"},
    {"wrong surface", "wrong surface rate",
     "share of the ground-truth hits the method hits but not within the tolerance on their object"},
    {"pos. err", "all-rays position error",
     "mean distance from the method's hit to the true one over the ground-truth hits, a miss "
     "scoring one bounding radius, bounding radii"},
    {"pos. err (hits)", "position error",
     "mean distance from the method's hit to the true one over the rays both hit, bounding radii; "
     "a dash where none"},
    {"PSNR dB", "image psnr", "PSNR of the shaded reflection against the ground truth's, dB"},
    {"steps", "steps", "mean search steps per ray"},
    {"cells", "cells", "mean texels and pyramid cells a search read per ray"},
    {"ns/ray", "time per ray", "what one more ray costs the method, fitted over batch sizes, ns"},
    {"x exact (Embree)", "exact trace and speedup",
     "Embree's time per ray on the same rays over the method's; above 1 the impostor is faster"},
    {"capture ms", "capture time", "wall-clock time of the impostor capture, ms"},
    {"silhouette samples (useful)", "silhouette samples",
     "covered texels no pinhole at the impostor centre could store, and those a hit used"},
    {"resolution lost", "resolution lost",
     "linear resolution given up to a wider field of view than the pinhole's"},
    {"raster vs exact: coverage, depth p99", "raster against exact",
     "texels whose coverage agrees between raster and exact capture; p99 of their depth gap"}};

std::string cell(const nlohmann::json& row, const std::string& key, const char* format = "{:.4f}") {
  if (!row.contains(key) || row[key].is_null()) return "";
  const nlohmann::json& v = row[key];
  if (v.is_number_float()) return fmt::format(fmt::runtime(format), v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// An error of no rays is undefined, a dash; a column the row lacks stays empty.
std::string error_cell(const nlohmann::json& row, const Column& c) {
  if (row.contains(c.name) && row[c.name].is_null()) return "—";
  return cell(row, c.name);
}

std::string percent(const nlohmann::json& row, const std::string& key) {
  if (row.contains(key) && row[key].is_null()) return "n/a";  // a share of nothing
  if (!row.contains(key) || !row[key].is_number()) return "";
  return fmt::format("{:.2f}%", 100.0 * row[key].get<double>());
}

// "97.12% (1234/1270)": a share with the counts it was taken over.
std::string counted(const nlohmann::json& row, const Column& share, const Column& count,
                    const Column& denominator) {
  const std::string p = percent(row, share.name);
  if (!row.contains(count.name) || !row.contains(denominator.name)) return p;
  return fmt::format("{} ({}/{})", p, cell(row, count.name), cell(row, denominator.name));
}

// Every point's warnings (planning's, as its metrics.json records them), one line each.
std::string warnings_section(const std::vector<nlohmann::json>& rows) {
  std::string md;
  for (const auto& row : rows)
    if (const auto w = row.find(column::kWarnings.name); w != row.end() && w->is_array())
      for (const auto& message : *w)
        md += fmt::format("- `{}`: {}\n", cell(row, column::kPoint.name),
                          message.is_string() ? message.get<std::string>() : message.dump());
  return md.empty() ? "" : "\n## Warnings\n\n" + md;
}

// results.jsonl, one JSON object per line. A damaged line refuses the report, at its line: a
// report that left a point out would mislead, and `occam merge` rebuilds the file from the
// points, which a bad line does not touch.
std::vector<nlohmann::json> read_result_rows(std::istream& in, const std::filesystem::path& file) {
  std::vector<nlohmann::json> rows;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty()) continue;
    nlohmann::json row = nlohmann::json::parse(line, nullptr, false);
    if (!row.is_object())
      throw Error(SourceLocation{file.string(), number},
                  fmt::format("{}; expected one JSON object per line, as occam run and occam merge "
                              "write them (occam merge {} rebuilds the file from the points)",
                              row.is_discarded() ? "not JSON" : "not a JSON object",
                              file.parent_path().string()));
    rows.push_back(std::move(row));
  }
  return rows;
}

// The row of every finished point in the folder, from its own params.json and metrics.json.
std::vector<nlohmann::json> every_finished_row(const std::filesystem::path& dir) {
  std::vector<nlohmann::json> rows;
  for (const std::string& id : finished_point_ids(dir)) {
    const std::filesystem::path file = store::point_dir(dir, id) / store::kParamsFile;
    std::ifstream in(file);
    const nlohmann::json params = nlohmann::json::parse(in, nullptr, false);
    if (!params.is_object())
      throw Error(SourceLocation{file.string()},
                  "not a JSON object; expected the point's parameters as occam run writes them");
    rows.push_back(read_result_row(dir, id, params).row);
  }
  return rows;
}

nlohmann::json read_manifest(const std::filesystem::path& dir) {
  nlohmann::json manifest = nlohmann::json::object();  // none yet while the first shards run
  if (std::ifstream m(dir / store::kManifestFile); m) {
    manifest = nlohmann::json::parse(m, nullptr, false);
    if (!manifest.is_object())
      throw Error(SourceLocation{(dir / store::kManifestFile).string()},
                  "not a JSON object; expected the manifest occam run and occam merge write");
  }
  return manifest;
}

// The parameters that vary are the ones worth a column.
// (at least two distinct values among the rows that have the key).
std::set<std::string> varying_parameters(const std::vector<nlohmann::json>& rows) {
  std::map<std::string, std::set<std::string>> seen_values;
  for (const auto& row : rows)
    for (auto it = row.begin(); it != row.end(); ++it)
      if (is_parameter_column(it.key())) seen_values[it.key()].insert(it->dump());
  std::set<std::string> varying;
  for (const auto& [key, values] : seen_values)
    if (values.size() > 1) varying.insert(key);
  return varying;
}

// The title, the code and device the points ran on, the last run's stages, and which points the
// report shows.
std::string report_opening(const std::filesystem::path& dir, const nlohmann::json& manifest,
                           const std::vector<nlohmann::json>& rows, bool all) {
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
  if (all)
    return md + fmt::format(
                    "Every finished point of the folder, {} of them, whichever plan it was run "
                    "with ({} lists the plans). The plots are the current plan's, in "
                    "[report.md](report.md).\n\n",
                    rows.size(), kRunsFolder);
  std::vector<std::string> ids;
  for (const auto& row : rows) ids.push_back(cell(row, column::kPoint.name));
  return md + other_points_note(dir, ids);
}

// Error against run time, and one plot per varying parameter, as plot_results.py drew them.
std::string plots_section(const std::filesystem::path& dir, const std::set<std::string>& varying,
                          bool plotted) {
  std::string md = "## Error against run time\n\n";
  if (std::filesystem::exists(dir / "error_vs_time.png"))
    md += "![error against run time](error_vs_time.png)\n\n";
  for (const std::string& key : varying) {
    // experiments/plot_results.py names it so.
    const std::string name(parameter_key(key));
    std::string file = "axis_" + name + ".png";
    std::replace(file.begin(), file.end() - 4, '.', '_');
    if (std::filesystem::exists(dir / file)) md += fmt::format("![{}]({})\n", name, file);
  }
  if (!plotted)
    md += "\n(plots: experiments/plot_results.py failed; is python3-matplotlib installed?)\n";
  return md;
}

// One point's line of the results table, in kResultColumns' order after its varying parameters.
std::string result_row(const nlohmann::json& row, const std::set<std::string>& varying) {
  // A point whose reflector shows the eye nothing of the object measured nothing: say so.
  using namespace column;
  const bool no_truth = row.contains(kMetricsTruthHits.name) && row[kMetricsTruthHits.name] == 0;
  std::string md = fmt::format("| {} | {} |", cell(row, kPoint.name),
                               no_truth ? "ok, no ground-truth hits" : cell(row, kStatus.name));
  for (const std::string& key : varying) md += " " + cell(row, key, "{:.4g}") + " |";
  const std::string sil = row.contains(kCaptureSilhouetteSamples.name)
                              ? fmt::format("{} ({})", cell(row, kCaptureSilhouetteSamples.name),
                                            cell(row, kCaptureSilhouetteSamplesUseful.name))
                              : "";
  const std::string raster =
      row.contains(kCaptureRasterCoverageAgreement.name)
          ? fmt::format("{}, {}", percent(row, kCaptureRasterCoverageAgreement.name),
                        cell(row, kCaptureRasterDepthErrorP99.name, "{:.1e}"))
          : "";
  return md +
         fmt::format(
             " {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | "
             "{} | {} |\n",
             counted(row, kMetricsCoverage, kMetricsCovered, kMetricsTruthHits),
             counted(row, kMetricsHitRate, kMetricsBothHit, kMetricsTruthHits),
             counted(row, kMetricsBandCoverage, kMetricsBandCovered, kMetricsBandTruthHits),
             counted(row, kMetricsHiddenCoverage, kMetricsHiddenCovered, kMetricsHiddenTruthHits),
             counted(row, kMetricsFalseHitRate, kMetricsFalseHits, kMetricsTruthMisses),
             counted(row, kMetricsWrongSurfaceRate, kMetricsWrongSurfaces, kMetricsTruthHits),
             error_cell(row, kMetricsPositionErrorAllMean),
             error_cell(row, kMetricsPositionErrorMean),
             no_truth ? "n/a" : cell(row, kMetricsImagePsnrDb.name, "{:.1f}"),
             cell(row, kMetricsStepsMean.name, "{:.1f}"),
             cell(row, kMetricsCellsMean.name, "{:.1f}"),
             cell(row, kMetricsNsPerRay.name, "{:.1f}"),
             cell(row, kMetricsSpeedupVsExact.name, "{:.2f}"),
             cell(row, kCaptureCaptureWallMs.name, "{:.1f}"), sil,
             percent(row, kCaptureResolutionLost.name), raster);
}

// The results table. Each measure's head links to its definition in the folder's own copy of
// docs/metrics.md, with a one-line definition as the link's title (a tooltip); without the copy,
// plain heads.
std::string results_section(const std::vector<nlohmann::json>& rows,
                            const std::set<std::string>& varying,
                            const CarriedDefinitions& definitions) {
  const bool linked = !definitions.pages.empty();
  const auto head = [&](const ResultColumn& c) {
    if (!linked) return std::string(c.title);
    return fmt::format("[{}](metrics.md#{} \"{}\")", c.title, heading_slug(c.heading),
                       c.definition);
  };
  std::string md = "\n## Results\n\n| point | status |";
  for (const std::string& key : varying) md += " " + std::string(parameter_key(key)) + " |";
  for (const ResultColumn& c : kResultColumns) md += " " + head(c) + " |";
  md += "\n|";
  for (size_t i = 0; i < 2 + std::size(kResultColumns) + varying.size(); ++i) md += "---|";
  md += "\n";
  for (const auto& row : rows) md += result_row(row, varying);
  md +=
      "\nEach share is followed by its count over its denominator; band and hidden come from one "
      "reference per scene (the pinhole at the impostor centre), the same for every row of that "
      "scene. ";
  md += linked ? "Definitions: [metrics.md](metrics.md), this folder's copy of occam's "
                 "docs/metrics.md."
               : fmt::format("The heads link to no definitions (`{}`).", definitions.missing);
  md += fmt::format(" All numbers: `{}`, `{}`.\n", store::kResultsCsv, store::kResultsJsonl);
  return md;
}

// The first 16 points' reflection, truth and error images, where the point wrote them.
std::string images_section(const std::filesystem::path& dir,
                           const std::vector<nlohmann::json>& rows) {
  std::string md =
      "\n## Images (reflection, ground truth, position error)\n\n| point | reflection | truth | "
      "error |\n|---|---|---|---|\n";
  size_t shown = 0;
  for (const auto& row : rows) {
    const std::string id = cell(row, column::kPoint.name);
    if (!std::filesystem::exists(store::point_dir(dir, id) / "reflection.png") || ++shown > 16)
      continue;
    md += fmt::format(
        "| {0} | ![]({0}/reflection.png) | ![]({0}/truth.png) | ![]({0}/error.png) |\n", id);
  }
  return md;
}

}  // namespace

std::filesystem::path write_report(const std::filesystem::path& dir, ReportScope scope) {
  store::check_schema_version(dir);
  const bool all = scope == ReportScope::kAll;
  std::ifstream in(dir / store::kResultsJsonl);
  if (!in)
    throw Error(SourceLocation{(dir / store::kResultsJsonl).string()},
                "no results here: run the experiment first");
  const std::vector<nlohmann::json> rows =
      all ? every_finished_row(dir) : read_result_rows(in, dir / store::kResultsJsonl);
  const nlohmann::json manifest = read_manifest(dir);
  const std::set<std::string> varying = varying_parameters(rows);
  // The plots are the current plan's (results.jsonl), drawn with report.md.
  const bool plotted = all || run_plot_script("plot_results.py", dir);
  std::string md = report_opening(dir, manifest, rows, all);
  md += camera_verdict_section(rows, dir);
  md += plots_section(dir, varying, plotted);
  const CarriedDefinitions definitions = carry_definitions(dir);
  md += results_section(rows, varying, definitions);
  md += warnings_section(rows);
  md += eye_angle_section(rows, dir);
  md += budget_section(rows, dir);
  md += images_section(dir, rows);
  const std::string name = all ? "report_all" : "report";
  write_text_atomically(dir / (name + ".md"), md);

  write_html_page(dir / (name + ".html"), manifest.value("experiment", dir.filename().string()), md,
                  definitions.pages);
  return dir / (name + ".md");
}

}  // namespace occam
