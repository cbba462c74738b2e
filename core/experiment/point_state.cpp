#include "experiment/point_state.h"

#include <fstream>

#include <nlohmann/json.hpp>

#include "experiment/runner.h"

namespace occam {

bool point_finished(const std::filesystem::path& dir, const std::string& version) {
  std::ifstream in(dir / "metrics.json");
  if (!in) return false;
  try {
    return nlohmann::json::parse(in).value("code_version", "") == version;
  } catch (const std::exception&) {
    return false;  // a torn or foreign file: compute again
  }
}

PointStatus point_status(const std::filesystem::path& dir, const std::string& version) {
  if (point_finished(dir, version)) return {PointState::kFinished, ""};
  if (std::ifstream in(dir / "error.json"); in) {
    std::string message = "(error.json unreadable)";
    try {
      message = nlohmann::json::parse(in).value("error", "");
    } catch (const std::exception&) {
    }
    return {PointState::kFailed, message.substr(0, message.find('\n'))};
  }
  if (std::filesystem::exists(dir / "params.json")) return {PointState::kStarted, ""};
  return {PointState::kMissing, ""};
}

std::vector<PointStatus> store_status(const std::filesystem::path& dir, const Plan& plan) {
  const std::string version = code_version();
  std::vector<PointStatus> status;
  for (const Point& p : plan.points) status.push_back(point_status(dir / p.id, version));
  return status;
}

}  // namespace occam
