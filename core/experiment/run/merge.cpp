#include "experiment/run/merge.h"

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "experiment/plan/plan_file.h"
#include "experiment/run/point_state.h"
#include "experiment/run/result_table.h"
#include "io/atomic_file.h"
#include "store/store_layout.h"

namespace occam {
namespace {

// The shards' manifests summed into one: the first names the code and machine, every shard
// adds its stage runs and point counts.
void merge_manifests(const std::filesystem::path& dir, size_t points) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(dir / store::kShardsFolder))
    for (const auto& e : std::filesystem::directory_iterator(dir / store::kShardsFolder))
      if (e.path().extension() == ".json") files.push_back(e.path());
  if (files.empty()) return;  // a whole run's manifest.json stays as it is
  std::sort(files.begin(), files.end());
  nlohmann::json merged, names = nlohmann::json::array();
  for (const auto& f : files) {
    nlohmann::json m;
    try {
      m = nlohmann::json::parse(std::ifstream(f));
    } catch (const std::exception&) {
      continue;  // written atomically, so only a foreign file lands here
    }
    names.push_back(f.filename().string());
    if (merged.is_null()) {
      merged = m;
      for (const char* k : {"computed", "skipped", "failed"}) merged[k] = 0;
      for (auto& [k, v] : merged["stage_runs"].items()) v = 0;
    }
    for (const char* k : {"computed", "skipped", "failed"})
      merged[k] = merged[k].get<size_t>() + m.value(k, size_t(0));
    for (auto& [k, v] : m["stage_runs"].items())
      merged["stage_runs"][k] = merged["stage_runs"].value(k, size_t(0)) + v.get<size_t>();
  }
  if (merged.is_null()) return;
  merged["points"] = points;
  merged["shards"] = names;
  write_text_atomically(dir / store::kManifestFile, merged.dump(2) + "\n");
}

}  // namespace

MergeSummary merge_results(const std::filesystem::path& dir) {
  store::check_schema_version(dir);  // before its plan.json, which another schema may spell apart
  const Plan plan = read_plan_file(dir);
  MergeSummary summary;
  summary.points = plan.points.size();
  const std::vector<PointStatus> status = store_status(dir, plan);
  for (size_t i = 0; i < status.size(); ++i) {
    summary.finished += status[i].state == PointState::kFinished;
    summary.failed += status[i].state == PointState::kFailed;
    if (status[i].state == PointState::kStarted || status[i].state == PointState::kMissing)
      summary.unfinished.push_back(plan.points[i].id);
  }
  write_result_tables(dir, plan);
  merge_manifests(dir, plan.points.size());
  return summary;
}

}  // namespace occam
