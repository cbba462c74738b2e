#include "experiment/run/point_state.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "experiment/run/runner.h"
#include "experiment/run/timing_record.h"
#include "store/store_layout.h"

namespace occam {

bool point_finished(const std::filesystem::path& dir, const std::string& version,
                    const MarginalCostOptions* timing) {
  std::ifstream in(dir / store::kMetricsFile);
  if (!in) return false;
  try {
    const nlohmann::json point = nlohmann::json::parse(in);
    return point.value("code_version", "") == version &&
           (!timing || timed_at_least(point, *timing));
  } catch (const std::exception&) {
    return false;  // a torn or foreign file: compute again
  }
}

PointStatus point_status(const std::filesystem::path& dir, const std::string& version) {
  if (point_finished(dir, version)) return {PointState::kFinished, ""};
  if (std::ifstream in(dir / store::kErrorFile); in) {
    std::string message = "(error.json unreadable)";
    try {
      message = nlohmann::json::parse(in).value("error", "");
    } catch (const std::exception&) {
    }
    return {PointState::kFailed, message.substr(0, message.find('\n'))};
  }
  if (std::filesystem::exists(dir / store::kParamsFile)) return {PointState::kStarted, ""};
  return {PointState::kMissing, ""};
}

std::vector<PointStatus> store_status(const std::filesystem::path& dir, const Plan& plan) {
  store::check_schema_version(dir);
  const std::string version = code_version();
  std::vector<PointStatus> status;
  for (const Point& p : plan.points)
    status.push_back(point_status(store::point_dir(dir, p.id), version));
  return status;
}

}  // namespace occam
