#include "experiment/run/run_history.h"

#include <algorithm>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "experiment/plan/plan_file.h"
#include "io/atomic_file.h"
#include "store/store_layout.h"
#include "util/error.h"

namespace occam {
namespace {

std::filesystem::path plan_folder(const std::filesystem::path& dir, const Plan& plan) {
  return dir / kRunsFolder / plan_key(plan);
}

std::vector<nlohmann::json> read_runs(const std::filesystem::path& file) {
  std::vector<nlohmann::json> runs;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    nlohmann::json run = nlohmann::json::parse(line, nullptr, false);
    if (run.is_object()) runs.push_back(std::move(run));
  }
  return runs;
}

std::string started(const RecordedPlan& p) {
  return p.runs.empty() ? "" : p.runs.front().value("started", "");
}

}  // namespace

std::string plan_key(const Plan& plan) {
  std::string ids;
  for (const Point& p : plan.points) ids += p.id + "\n";
  return hash_hex(ids);
}

void record_plan(const std::filesystem::path& dir, const Descriptor& descriptor, const Plan& plan) {
  const std::filesystem::path folder = plan_folder(dir, plan);
  std::filesystem::create_directories(folder);
  write_plan_file(folder, plan);
  write_text_atomically(folder / "descriptor.toml", descriptor.text);
}

void record_run(const std::filesystem::path& dir, const Plan& plan, const nlohmann::json& run) {
  const std::filesystem::path file = plan_folder(dir, plan) / "runs.jsonl";
  // One short line in append mode: shards of the plan may append side by side.
  std::ofstream out(file, std::ios::app);
  out << run.dump() << "\n";
  if (!out) throw Error(SourceLocation{file.string()}, "could not append the run's record");
}

std::vector<RecordedPlan> recorded_plans(const std::filesystem::path& dir) {
  std::vector<RecordedPlan> plans;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir / kRunsFolder, ec)) {
    if (!entry.is_directory()) continue;
    RecordedPlan p;
    p.key = entry.path().filename().string();
    try {
      for (const Point& point : read_plan_file(entry.path()).points)
        p.point_ids.push_back(point.id);
    } catch (const Error&) {
      continue;  // a plan being written, or damaged: nothing to attribute points to
    }
    p.runs = read_runs(entry.path() / "runs.jsonl");
    plans.push_back(std::move(p));
  }
  std::sort(plans.begin(), plans.end(), [](const RecordedPlan& a, const RecordedPlan& b) {
    return std::make_pair(started(a), a.key) < std::make_pair(started(b), b.key);
  });
  return plans;
}

std::vector<std::string> finished_point_ids(const std::filesystem::path& dir) {
  std::vector<std::string> ids;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.is_directory() && std::filesystem::exists(entry.path() / store::kMetricsFile))
      ids.push_back(entry.path().filename().string());
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::string other_points_note(const std::filesystem::path& dir,
                              const std::vector<std::string>& current) {
  const std::set<std::string> in_plan(current.begin(), current.end());
  std::set<std::string> others;
  for (const std::string& id : finished_point_ids(dir))
    if (!in_plan.contains(id)) others.insert(id);
  if (others.empty()) return "";
  std::string from;
  std::set<std::string> attributed;
  for (const RecordedPlan& p : recorded_plans(dir)) {
    size_t count = 0;
    for (const std::string& id : p.point_ids)
      if (others.contains(id)) {
        ++count;
        attributed.insert(id);
      }
    if (count == 0) continue;
    const nlohmann::json last = p.runs.empty() ? nlohmann::json::object() : p.runs.back();
    from += fmt::format("; {} from `{}/{}` (`{}`, last run {})", count, kRunsFolder, p.key,
                        last.value("descriptor_file", "?"), last.value("finished", "?"));
  }
  if (attributed.size() < others.size())
    from +=
        fmt::format("; {} from runs recorded in no plan here", others.size() - attributed.size());
  return fmt::format(
      "This folder also holds {} finished point{} of other plans, left out of the tables below{}. "
      "`occam report --all` tables every finished point (`report_all.md`).\n\n",
      others.size(), others.size() == 1 ? "" : "s", from);
}

}  // namespace occam
