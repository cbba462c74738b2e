#include "experiment/plan/stage_estimate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <system_error>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiment/plan/stage_table.h"
#include "store/store_layout.h"
#include "util/median.h"

namespace occam {

namespace {

// The sum of the fields of `object` that are numbers; empty when none is.
std::optional<double> sum_of(const nlohmann::json& object,
                             const std::vector<std::string_view>& fields) {
  if (!object.is_object()) return std::nullopt;
  std::optional<double> sum;
  for (std::string_view f : fields)
    if (const auto v = object.find(f); v != object.end() && v->is_number())
      sum = sum.value_or(0.0) + v->get<double>();
  return sum;
}

// The stage times one finished point recorded, stage by stage: its first frame's run of a keyed
// stage, each frame's of one run per frame.
using PointTimes = std::array<std::vector<double>, kStageCount>;

PointTimes point_times(const nlohmann::json& point) {
  PointTimes t;
  for (const StageDef& stage : stage_table()) {
    if (stage.timed_by.empty()) continue;
    std::vector<double>& ms = t[size_t(stage.id)];
    const auto section = point.find(stage.timed_in);
    const auto frames = point.find("frames");
    if (!stage.make_key && frames != point.end() && frames->is_array()) {
      for (const nlohmann::json& f : *frames)
        if (const auto v = sum_of(f, stage.timed_by)) ms.push_back(*v);
    } else if (section != point.end()) {
      if (const auto v = sum_of(*section, stage.timed_by)) ms.push_back(*v);
    }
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

StageEstimate estimate(const std::string& stage, size_t runs, const std::vector<double>& measured,
                       const std::vector<double>& recorded) {
  StageEstimate e{stage, runs, true, measured.size(), recorded.size(), std::nullopt};
  if (runs == 0 || recorded.empty()) return e;
  double ms = 0;
  for (double m : measured) ms += m;
  ms += double(runs - measured.size()) * median(recorded);
  if (std::isfinite(ms)) e.ms = ms;  // times past the range of a double estimate nothing
  return e;
}

StageEstimate keyed_estimate(const std::string& stage, size_t runs, const KeyedRuns& keyed) {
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
  std::vector<StageEstimate> out;
  for (const StageDef& stage : stage_table()) {
    const size_t runs = plan.stages[stage.id];
    const std::string name(stage.name);
    if (stage.timed_by.empty()) {
      out.push_back({name, runs, false, 0, 0, std::nullopt});
      continue;
    }
    const size_t s = size_t(stage.id);
    KeyedRuns keyed;
    std::vector<double> per_frame_measured;
    for (const auto& [id, t] : points)
      keyed.recorded.insert(keyed.recorded.end(), t[s].begin(), t[s].end());
    for (const Point& p : plan.points) {
      for (const Frame& f : p.frames)
        if (const std::string& key = stage_key(stage, p.settings, f); !key.empty())
          keyed.by_key[key];
      const auto recorded = points.find(p.id);
      if (recorded == points.end() || recorded->second[s].empty()) continue;
      const std::vector<double>& ms = recorded->second[s];
      if (!stage.make_key) {  // each frame's run
        const size_t frames = std::min(ms.size(), p.frames.size());
        per_frame_measured.insert(per_frame_measured.end(), ms.begin(), ms.begin() + frames);
      } else if (const std::string& key = stage_key(stage, p.settings, p.frames[0]); !key.empty()) {
        keyed.by_key[key] = ms.front();  // a point records its first frame's run
      }
    }
    out.push_back(stage.make_key ? keyed_estimate(name, runs, keyed)
                                 : estimate(name, runs, per_frame_measured, keyed.recorded));
  }
  out.push_back({"metrics", plan.points.size(), false, 0, 0, std::nullopt});
  out.push_back({"outputs", plan.points.size(), false, 0, 0, std::nullopt});
  return out;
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
