#include "experiment/score/score_report.h"

#include <map>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiment/report/plot_script.h"
#include "io/atomic_file.h"
#include "util/suggest.h"

namespace occam {
namespace {

std::string percent(const std::optional<double>& v) {
  return v ? fmt::format("{:.2f}%", 100.0 * *v) : "n/a";
}

std::string number(const std::optional<double>& v, const char* format = "{:.4f}") {
  return v ? fmt::format(fmt::runtime(format), *v) : "n/a";
}

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

// The index of each camera's best point on each scene: highest coverage, then the faster.
std::map<std::pair<std::string, std::string>, size_t> best_points(const ScoreResult& r) {
  std::map<std::pair<std::string, std::string>, size_t> best;
  const auto& pts = r.run.points;
  for (size_t i = 0; i < pts.size(); ++i) {
    const auto key = std::make_pair(pts[i].scene, pts[i].camera);
    auto it = best.find(key);
    if (it == best.end()) {
      best[key] = i;
      continue;
    }
    const ScorePoint& b = pts[it->second];
    const double ci = pts[i].coverage.value_or(-1), cb = b.coverage.value_or(-1);
    if (ci > cb || (ci == cb && pts[i].ns_per_ray < b.ns_per_ray)) it->second = i;
  }
  return best;
}

nlohmann::json score_json(const ScoreResult& r) {
  nlohmann::json points = nlohmann::json::array();
  for (size_t i = 0; i < r.run.points.size(); ++i) {
    const ScorePoint& p = r.run.points[i];
    points.push_back({{"scene", p.scene},
                      {"camera", p.camera},
                      {"method", p.method},
                      {"resolution", p.resolution},
                      {"point", p.point},
                      {"frames", p.frames},
                      {"truth_hits", p.truth_hits},
                      {"coverage", optional_json(p.coverage)},
                      {"band_coverage", optional_json(p.band_coverage)},
                      {"hidden_coverage", optional_json(p.hidden_coverage)},
                      {"position_error", optional_json(p.position_error)},
                      {"psnr_db", optional_json(p.psnr_db)},
                      {"ns_per_ray", p.ns_per_ray},
                      {"capture_ms", p.capture_ms},
                      {"on_front", bool(r.ranking.on_front[i])}});
  }
  nlohmann::json ranking = nlohmann::json::array();
  for (const CameraRank& c : r.ranking.cameras)
    ranking.push_back({{"rank", c.rank},
                       {"camera", c.camera},
                       {"fronts", c.fronts},
                       {"front_scenes", c.front_scenes},
                       {"area", c.area},
                       {"scenes", c.scenes}});
  nlohmann::json tuning = nlohmann::json::array();
  for (const TriedSetting& t : r.tuning)
    tuning.push_back({{"set", t.set}, {"mean_coverage", t.mean_coverage}});
  nlohmann::json scenes = nlohmann::json::array();
  for (const SuiteScene& s : r.scenes)
    scenes.push_back({{"name", s.name},
                      {"file", std::filesystem::path(s.file).filename().string()},  // in the suite
                      {"question", s.question}});
  return {{"camera", r.camera},
          {"suite_version", r.suite_version},
          {"code_version", r.code_version},
          {"sets", r.sets},
          {"tuned", r.tuned},
          {"tuning", tuning},
          {"timed", r.timed},
          {"front_floor", r.floor},
          {"cameras", r.cameras},
          {"scenes", scenes},
          {"ranking", ranking},
          {"points", points},
          {"failures", r.run.failures},
          {"computed", r.run.computed},
          {"reused", r.run.reused}};
}

}  // namespace

std::string score_markdown(const ScoreResult& r) {
  std::string md = fmt::format("# occam score {}\n\n", r.camera);
  md += fmt::format("Suite version {}, code `{}`", r.suite_version, r.code_version);
  if (!r.sets.empty()) md += fmt::format(", --set {}", join(r.sets, " "));
  md += ".";
  if (!r.tuning.empty())
    md += fmt::format(" `--tune` tried the defaults and {} settings and chose {}.",
                      r.tuning.size() - 1, r.tuned.empty() ? "the defaults" : join(r.tuned, " "));
  md += fmt::format(" Points: {} computed, {} read from the cache.\n\n", r.run.computed,
                    r.run.reused);
  md += r.timed ? "Ranked by the scenes on whose error (1 - coverage) against ns-per-ray Pareto "
                  "front a camera has a point, then by the area under its coverage against "
                  "log ns-per-ray curve (mean over scenes)"
                : "Ranked on coverage alone (`--untimed`): by the scenes where a camera has the "
                  "best coverage, then by its best coverage (mean over scenes)";
  md += fmt::format("; points covering under {:.0f}% of the scene's best are off the front.\n\n",
                    100.0 * r.floor);
  md += "| rank | camera | scenes on the front | area under coverage-vs-time | scenes |\n";
  md += "| --- | --- | --- | --- | --- |\n";
  for (const CameraRank& c : r.ranking.cameras)
    md += fmt::format(
        "| {} | {} | {} of {}{} | {:.4f} | {} |\n", c.rank, c.camera, c.fronts, r.scenes.size(),
        c.front_scenes.empty() ? "" : " (" + join(c.front_scenes, ", ") + ")", c.area, c.scenes);
  md +=
      "\nPer scene, each camera's best point (highest coverage over the scene's frames, then the "
      "faster); * where the camera has a point on the scene's front.\n\n";
  md +=
      "| scene | camera | method, resolution | coverage | band coverage | hidden coverage | "
      "position error (all rays) | PSNR dB | ns per ray | capture ms | front |\n";
  md += "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  const auto best = best_points(r);
  for (const SuiteScene& s : r.scenes)
    for (const std::string& camera : r.cameras) {
      const auto it = best.find({s.name, camera});
      if (it == best.end()) {
        md += fmt::format("| {} | {} | no point | | | | | | | | |\n", s.name, camera);
        continue;
      }
      const ScorePoint& p = r.run.points[it->second];
      bool front = false;
      for (size_t i = 0; i < r.run.points.size(); ++i)
        front |= r.ranking.on_front[i] && r.run.points[i].scene == s.name &&
                 r.run.points[i].camera == camera;
      md += fmt::format("| {} | {} | {} {} | {} | {} | {} | {} | {} | {:.0f} | {:.2f} | {} |\n",
                        s.name, camera, p.method, p.resolution, percent(p.coverage),
                        percent(p.band_coverage), percent(p.hidden_coverage),
                        number(p.position_error), number(p.psnr_db, "{:.2f}"), p.ns_per_ray,
                        p.capture_ms, front ? "*" : "");
    }
  md += "\nScenes (experiments/suite/):\n\n";
  for (const SuiteScene& s : r.scenes) md += fmt::format("- **{}**: {}\n", s.name, s.question);
  if (!r.run.failures.empty()) {
    md += "\nNot scored:\n\n";
    for (const std::string& f : r.run.failures) md += "- " + f + "\n";
  }
  return md;
}

std::filesystem::path write_score(const ScoreResult& r, const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  write_text_atomically(out / "score.json", score_json(r).dump(2) + "\n");
  std::string md = score_markdown(r);
  if (run_plot_script("plot_score.py", out))
    md += "\n![coverage against ns per ray, per scene](score_fronts.png)\n";
  else
    md += "\n(plots: experiments/plot_score.py failed; is python3-matplotlib installed?)\n";
  write_text_atomically(out / "score.md", md);
  return out / "score.md";
}

}  // namespace occam
