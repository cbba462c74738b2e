#include "experiment/score/score_suite.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cameras/registry.h"
#include "experiment/run/runner.h"
#include "experiment/spec/descriptor.h"
#include "intersect/method.h"
#include "params/value_parse.h"
#include "store/store_layout.h"
#include "util/error.h"
#include "util/median.h"
#include "util/runtime_files.h"
#include "util/suggest.h"

namespace occam {
namespace {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(SourceLocation{path.string()}, "cannot read the file");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The descriptor's opening comment block as one line: the question its scene asks.
std::string header_question(const std::string& text) {
  std::istringstream in(text);
  std::string line, question;
  while (std::getline(in, line) && line.rfind("#", 0) == 0) {
    const size_t start = line.find_first_not_of("# ");
    if (start == std::string::npos) continue;
    question += (question.empty() ? "" : " ") + line.substr(start);
  }
  return question;
}

// The scene's descriptor with the --set values and one zip axis of (camera, method) pairs.
Descriptor scored_descriptor(const SuiteScene& scene, const SuiteRunOptions& options,
                             std::vector<std::string>& failures) {
  Descriptor d = read_descriptor(scene.file);
  std::vector<std::string> methods = options.methods;
  for (const std::string& s : options.sets) {
    auto [key, value] = parse_assignment(s, "--set");
    const SourceLocation where{"--set " + key};
    if (key == "impostor.camera")
      throw Error(where,
                  "the score chooses the cameras; expected the camera as the command's "
                  "argument, not --set impostor.camera");
    apply_override(d, key, value, where);
    if (key == "intersect.method") methods = {std::get<std::string>(d.base.at(key).value)};
  }
  for (const SweepAxis& axis : d.axes)
    for (const std::string& k : axis.keys)
      if (k == "impostor.camera" || k == "intersect.method")
        throw Error(axis.where, fmt::format("suite descriptors must not sweep '{}': the score "
                                            "sweeps cameras and methods itself",
                                            k));
  SweepAxis pairs{.keys = {"impostor.camera", "intersect.method"},
                  .values = {},
                  .where = SourceLocation{"occam score (cameras and methods)"}};
  for (const std::string& camera : options.cameras) {
    const std::vector<std::string> runnable = supported_methods(camera, methods);
    if (runnable.empty())
      failures.push_back(fmt::format("{}: camera '{}' runs none of the methods {}", scene.name,
                                     camera, join(methods, ", ")));
    for (const std::string& m : runnable)
      pairs.values.push_back({{camera, pairs.where}, {m, pairs.where}});
  }
  if (pairs.values.empty())
    throw Error(pairs.where, fmt::format("no camera of {} runs any of the methods {}",
                                         join(options.cameras, ", "), join(methods, ", ")));
  d.axes.push_back(std::move(pairs));
  return d;
}

std::optional<double> share(size_t part, size_t whole) {
  if (whole == 0) return std::nullopt;  // a share of nothing is no number
  return double(part) / double(whole);
}

size_t count(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<size_t>() : 0;
}

}  // namespace

std::vector<std::string> supported_methods(const std::string& camera,
                                           const std::vector<std::string>& methods) {
  const auto model = make_camera<double>(camera, ParamSet{}, SourceLocation{"occam score"});
  std::vector<std::string> out;
  for (const std::string& m : methods)
    if (method_supports(parse_method(m, SourceLocation{"occam score"}), model->caps()))
      out.push_back(m);
  return out;
}

std::filesystem::path default_suite_dir() {
  return runtime_file("experiments/suite");
}

Suite read_suite(const std::filesystem::path& dir) {
  Suite suite;
  const std::filesystem::path version = dir / "VERSION";
  if (!std::filesystem::exists(version))
    throw Error(SourceLocation{version.string()},
                "no suite version here; expected a suite folder such as experiments/suite/ "
                "with a VERSION file and scene descriptors");
  std::istringstream(read_text(version)) >> suite.version;
  if (suite.version.empty())
    throw Error(SourceLocation{version.string()}, "empty; expected the suite's version");
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty())
    throw Error(SourceLocation{dir.string()}, "no *.toml scene descriptors in the suite folder");
  for (const auto& f : files)
    suite.scenes.push_back({f.stem().string(), f.string(), header_question(read_text(f))});
  return suite;
}

ScorePoint score_point_of(const std::string& text) {
  const nlohmann::json m = nlohmann::json::parse(text);
  const nlohmann::json frames =
      m.contains("frames") ? m["frames"] : nlohmann::json::array({m.at("metrics")});
  ScorePoint p;
  p.frames = frames.size();
  size_t covered = 0, band = 0, band_truth = 0, hidden = 0, hidden_truth = 0;
  double error = 0, psnr = 0;
  size_t errors = 0, psnrs = 0;
  std::vector<double> ns;
  for (const nlohmann::json& f : frames) {
    covered += count(f, "covered");
    p.truth_hits += count(f, "truth_hits");
    band += count(f, "band_covered");
    band_truth += count(f, "band_truth_hits");
    hidden += count(f, "hidden_covered");
    hidden_truth += count(f, "hidden_truth_hits");
    if (f.contains("position_error_all_mean") && f["position_error_all_mean"].is_number()) {
      error += f["position_error_all_mean"].get<double>();
      ++errors;
    }
    if (f.contains("image_psnr_db") && f["image_psnr_db"].is_number()) {
      psnr += f["image_psnr_db"].get<double>();
      ++psnrs;
    }
    if (f.contains("ns_per_ray") && f["ns_per_ray"].is_number())
      ns.push_back(f["ns_per_ray"].get<double>());
  }
  p.coverage = share(covered, p.truth_hits);
  p.band_coverage = share(band, band_truth);
  p.hidden_coverage = share(hidden, hidden_truth);
  if (errors) p.position_error = error / double(errors);
  if (psnrs) p.psnr_db = psnr / double(psnrs);
  p.ns_per_ray = median(std::move(ns));
  if (m.contains("capture") && m["capture"].contains("capture_ms"))
    p.capture_ms = m["capture"]["capture_ms"].get<double>();
  return p;
}

SuiteRun run_suite(const Suite& suite, const SuiteRunOptions& options) {
  SuiteRun run;
  PlannedObjects objects;  // a mesh two scenes share is loaded once
  RunOptions run_options;
  run_options.results_root = options.cache;
  run_options.force = options.force;
  run_options.timing = options.timing;
  run_options.wait = true;  // two scores sharing a cache take each scene in turn
  for (const SuiteScene& scene : suite.scenes) {
    const Descriptor d = scored_descriptor(scene, options, run.failures);
    const Plan plan = make_plan(d, PlanOptions{.max_points = kMaxPlanPoints, .objects = &objects});
    for (const std::string& w : plan.warnings) fmt::print(stderr, "occam: warning: {}\n", w);
    fmt::print("occam score: scene {} ({} points)\n", scene.name, plan.points.size());
    const RunSummary s = run_experiment(d, plan, run_options);
    run.computed += s.computed;
    run.reused += s.skipped;
    run.ran += s.ran;
    for (const Point& p : plan.points) {
      const std::filesystem::path metrics = store::point_dir(s.dir, p.id) / store::kMetricsFile;
      if (!std::filesystem::exists(metrics)) {
        run.failures.push_back(
            fmt::format("{}: point {} ({} {}) failed; see {}", scene.name, p.id,
                        p.settings.impostor.camera, method_name(p.settings.intersect.method),
                        (store::point_dir(s.dir, p.id) / store::kErrorFile).string()));
        continue;
      }
      ScorePoint sp = score_point_of(read_text(metrics));
      sp.scene = scene.name;
      sp.camera = p.settings.impostor.camera;
      sp.method = method_name(p.settings.intersect.method);
      sp.point = p.id;
      sp.resolution = p.settings.impostor.resolution;
      run.points.push_back(std::move(sp));
    }
  }
  return run;
}

}  // namespace occam
