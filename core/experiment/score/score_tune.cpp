#include "experiment/score/score_tune.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "cameras/registry.h"
#include "impostor/placement.h"
#include "params/value_parse.h"
#include "util/error.h"
#include "util/suggest.h"

namespace occam {
namespace {

// The mean coverage of `camera` over the suite, at one resolution and method, or -1 when the
// setting is refused (a value that breaks another parameter's constraint).
double mean_coverage(const Suite& suite, const ScoreOptions& options,
                     const std::vector<std::string>& sets) {
  SuiteRunOptions run;
  run.cameras = {options.camera};
  run.sets = sets;
  run.cache = options.cache;
  run.force = options.force;
  // Tuning ranks on coverage: untimed, and so its points are timed when the score reaches them.
  run.timing.reset();
  try {
    const SuiteRun r = run_suite(suite, run);
    double sum = 0;
    for (const ScorePoint& p : r.points) sum += p.coverage.value_or(0.0);
    // A scene whose point failed counts as 0, so failing cannot raise the mean.
    return sum / double(std::max<size_t>(suite.scenes.size(), 1));
  } catch (const Error& e) {
    fmt::print("occam score --tune: {} refused: {}\n", join(sets, " "), e.what());
    return -1.0;
  }
}

double default_of(const ParamSpec& spec) {
  return spec.type == ParamType::kInt ? double(std::get<int64_t>(spec.default_value))
                                      : std::get<double>(spec.default_value);
}

bool in_range(const ParamSpec& spec, double v) {
  return (spec.min_open ? v > spec.min : v >= spec.min) &&
         (spec.max_open ? v < spec.max : v <= spec.max);
}

std::string set_text(const std::string& key, double value, ParamType type) {
  return type == ParamType::kInt ? fmt::format("{}={}", key, int64_t(std::llround(value)))
                                 : fmt::format("{}={:.6g}", key, value);
}

}  // namespace

std::vector<std::string> tunable_parameters(const std::string& camera,
                                            const std::vector<std::string>& sets) {
  const CameraEntry& entry = find_camera(camera, SourceLocation{"occam score"});
  // What placement sets (the view frame, image and depth range, and the fit_to_object keys).
  const ParamSet placed =
      place_camera(entry, BoundingSphere{glm::dvec3(0.0), 1.0}, glm::dvec3(1, 0, 0), 256);
  std::set<std::string> fixed;
  for (const auto& [key, value] : placed.values()) fixed.insert(key);
  for (const std::string& s : sets) {
    const std::string key = canonical_key(parse_assignment(s, "--set").first);
    if (key.rfind(camera + ".", 0) == 0) fixed.insert(key.substr(camera.size() + 1));
  }
  std::vector<std::string> out;
  for (const ParamSpec& spec : entry.parameters().specs()) {
    if (fixed.count(spec.name)) continue;
    if (spec.type != ParamType::kFloat && spec.type != ParamType::kInt) continue;
    const double def = default_of(spec);
    // 0 and a default at the end of its range are switches, not sizes (fx = 0: from the field
    // of view; cx = -1: the image centre).
    if (def != 0.0 && def != spec.min && def != spec.max) out.push_back(spec.name);
  }
  return out;
}

std::vector<TuneStep> tuning_steps(const std::string& camera,
                                   const std::vector<std::string>& sets) {
  const ParamTable& table = find_camera(camera, SourceLocation{"occam score"}).parameters();
  const std::vector<std::string> names = tunable_parameters(camera, sets);
  std::vector<TuneStep> steps;
  const size_t pairs = kTuneSettings / 2;
  for (size_t i = 0; i < names.size(); ++i) {
    const ParamSpec& spec = *table.find(names[i]);
    const double def = default_of(spec);
    // The budget's pairs dealt one a turn: the first parameters get the remainder.
    const int h = int(std::max<size_t>(1, pairs / names.size() + (i < pairs % names.size())));
    TuneStep step{names[i], {}};
    for (int k = -h; k <= h; ++k) {
      double v = def * std::exp2(double(k) / h);
      if (spec.type == ParamType::kInt) v = double(std::llround(v));
      const bool repeated =
          std::find(step.values.begin(), step.values.end(), v) != step.values.end();
      if (k != 0 && v != def && !repeated && in_range(spec, v)) step.values.push_back(v);
    }
    steps.push_back(std::move(step));
  }
  return steps;
}

ScoreTuning tune_camera(const Suite& suite, const ScoreOptions& options) {
  const CameraEntry& entry = find_camera(options.camera, SourceLocation{"occam score"});
  std::vector<std::string> base = options.sets;
  const auto given = [&](const std::string& key) {
    return std::any_of(options.sets.begin(), options.sets.end(), [&](const std::string& s) {
      return canonical_key(parse_assignment(s, "--set").first) == key;
    });
  };
  if (!given("impostor.resolution")) base.push_back("impostor.resolution=256");
  const std::vector<std::string> methods =
      supported_methods(options.camera, SuiteRunOptions{}.methods);
  if (methods.empty())
    throw Error(SourceLocation{"--tune"},
                fmt::format("camera '{}' runs none of the suite's methods", options.camera));
  if (!given("intersect.method")) base.push_back("intersect.method=" + methods.front());
  ScoreTuning tuning;
  double best = mean_coverage(suite, options, base);
  tuning.tried.push_back({"", best});
  fmt::print("occam score --tune: {} at its defaults: mean coverage {:.4f}\n", options.camera,
             best);
  for (const TuneStep& step : tuning_steps(options.camera, options.sets)) {
    const ParamType type = entry.parameters().find(step.name)->type;
    const std::string key = options.camera + "." + step.name;
    std::string kept;
    for (const double v : step.values) {
      std::vector<std::string> sets = base;
      sets.insert(sets.end(), tuning.chosen.begin(), tuning.chosen.end());
      sets.push_back(set_text(key, v, type));
      const double coverage = mean_coverage(suite, options, sets);
      tuning.tried.push_back({sets.back(), coverage});
      fmt::print("occam score --tune: {}: mean coverage {:.4f}\n", sets.back(), coverage);
      if (coverage > best) {
        best = coverage;
        kept = sets.back();
      }
    }
    if (!kept.empty()) tuning.chosen.push_back(kept);
  }
  fmt::print("occam score --tune: chose {}\n",
             tuning.chosen.empty() ? "the defaults" : join(tuning.chosen, " "));
  return tuning;
}

}  // namespace occam
