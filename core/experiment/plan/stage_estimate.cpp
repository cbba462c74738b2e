#include "experiment/plan/stage_estimate.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <system_error>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "store/store_layout.h"
#include "util/median.h"

namespace occam {

namespace {

// The sum of the fields of `section` that are numbers; empty when none is.
std::optional<double> sum_of(const nlohmann::json& point, const char* section,
                             std::initializer_list<const char*> fields) {
  const auto s = point.find(section);
  if (s == point.end() || !s->is_object()) return std::nullopt;
  std::optional<double> sum;
  for (const char* f : fields)
    if (const auto v = s->find(f); v != s->end() && v->is_number())
      sum = sum.value_or(0.0) + v->get<double>();
  return sum;
}

// The stage times one finished point recorded.
struct PointTimes {
  std::optional<double> capture_ms, refraction_ms;
  std::vector<double> intersection_ms;  // each frame's stage wall time
};

PointTimes point_times(const nlohmann::json& point) {
  PointTimes t;
  t.capture_ms = sum_of(point, "capture", {"capture_wall_ms", "exact_ms"});
  t.refraction_ms = sum_of(point, "refraction", {"exact_ms", "exit_method_ms", "exit_capture_ms"});
  const auto frames = point.find("frames");
  if (frames != point.end() && frames->is_array()) {
    for (const nlohmann::json& f : *frames)
      if (const auto v = f.find("intersection_wall_ms"); v != f.end() && v->is_number())
        t.intersection_ms.push_back(v->get<double>());
  } else if (const auto v = sum_of(point, "metrics", {"intersection_wall_ms"})) {
    t.intersection_ms.push_back(*v);
  }
  return t;
}

// Every finished point of the folder, by id.
std::map<std::string, PointTimes> recorded_points(const std::filesystem::path& store) {
  std::map<std::string, PointTimes> out;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(store, error)) {
    std::ifstream in(entry.path() / store::kMetricsFile);
    if (!in) continue;
    const nlohmann::json point = nlohmann::json::parse(in, nullptr, false);
    if (point.is_object()) out[entry.path().filename().string()] = point_times(point);
  }
  return out;
}

// A stage whose runs are keyed: measured where a recorded point of the plan has the key.
struct KeyedRuns {
  std::map<std::string, std::optional<double>> by_key;  // every key the plan runs
  std::vector<double> recorded;                         // every run the folder holds
};

StageEstimate estimate(const char* stage, size_t runs, const std::vector<double>& measured,
                       const std::vector<double>& recorded) {
  StageEstimate e{stage, runs, true, measured.size(), recorded.size(), std::nullopt};
  if (runs == 0 || recorded.empty()) return e;
  double ms = 0;
  for (double m : measured) ms += m;
  ms += double(runs - measured.size()) * median(recorded);
  if (std::isfinite(ms)) e.ms = ms;  // times past the range of a double estimate nothing
  return e;
}

StageEstimate keyed_estimate(const char* stage, size_t runs, const KeyedRuns& keyed) {
  std::vector<double> measured;
  for (const auto& [key, ms] : keyed.by_key)
    if (ms) measured.push_back(*ms);
  return estimate(stage, runs, measured, keyed.recorded);
}

std::string milliseconds(double ms) {
  return ms < 1000 ? fmt::format("{:.3g} ms", ms) : fmt::format("{:.3g} s", ms / 1000);
}

}  // namespace

std::vector<StageEstimate> estimate_stages(const Plan& plan, const std::filesystem::path& store) {
  const std::map<std::string, PointTimes> points = recorded_points(store);
  KeyedRuns captures, refractions;
  std::vector<double> intersections_measured, intersections_recorded;
  for (const auto& [id, t] : points) {
    if (t.capture_ms) captures.recorded.push_back(*t.capture_ms);
    if (t.refraction_ms) refractions.recorded.push_back(*t.refraction_ms);
    intersections_recorded.insert(intersections_recorded.end(), t.intersection_ms.begin(),
                                  t.intersection_ms.end());
  }
  for (const Point& p : plan.points) {
    for (const Frame& f : p.frames) {
      if (!f.capture_key.empty()) captures.by_key[f.capture_key];
      if (!f.truth_key.empty() && p.settings.scene.refracts()) refractions.by_key[f.truth_key];
    }
    const auto recorded = points.find(p.id);
    if (recorded == points.end()) continue;
    // A point records its first frame's capture and refraction.
    const PointTimes& t = recorded->second;
    if (t.capture_ms && !p.capture_key.empty()) captures.by_key[p.capture_key] = t.capture_ms;
    if (t.refraction_ms && !p.frames[0].truth_key.empty())
      refractions.by_key[p.frames[0].truth_key] = t.refraction_ms;
    const size_t frames = std::min(t.intersection_ms.size(), p.frames.size());
    intersections_measured.insert(intersections_measured.end(), t.intersection_ms.begin(),
                                  t.intersection_ms.begin() + frames);
  }
  const StageCounts& c = plan.stages;
  const auto unrecorded = [](const char* stage, size_t runs) {
    return StageEstimate{stage, runs, false, 0, 0, std::nullopt};
  };
  return {unrecorded("scene load", c.scenes),
          unrecorded("ground truth", c.ground_truths),
          keyed_estimate("refraction", c.refractions, refractions),
          unrecorded("reference", c.references),
          keyed_estimate("capture", c.captures, captures),
          unrecorded("envmap capture", c.envmap_captures),
          estimate("intersection", c.intersections, intersections_measured, intersections_recorded),
          unrecorded("metrics", plan.points.size()),
          unrecorded("outputs", plan.points.size())};
}

std::string describe_estimates(const std::vector<StageEstimate>& estimates,
                               const std::filesystem::path& store) {
  std::string s = fmt::format("estimated cost, from the stage times earlier runs recorded in {}:\n",
                              store.string());
  std::optional<double> total;
  for (const StageEstimate& e : estimates) {
    s += fmt::format("  {}: {} run(s), ", e.stage, e.runs);
    if (e.runs == 0) {
      s += "nothing to estimate\n";
    } else if (!e.recorded_by_points) {
      s += "no estimate available (points do not record its time)\n";
    } else if (!e.ms) {
      s += "no estimate available (no point there recorded its time)\n";
    } else {
      total = total.value_or(0.0) + *e.ms;
      s += fmt::format("about {} ({} measured", milliseconds(*e.ms), e.measured);
      if (e.measured < e.runs)
        s += fmt::format(", {} at the median of the {} recorded", e.runs - e.measured, e.recorded);
      s += ")\n";
    }
  }
  if (total) s += fmt::format("  the estimated stages together: about {}\n", milliseconds(*total));
  return s;
}

}  // namespace occam
