#include "experiment/run/frame_summary.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "metrics/eye_angle_curve.h"

namespace occam {

nlohmann::json view_summary(const Point& p, const nlohmann::json& frames, double centre_distance,
                            double bounding_radius) {
  std::vector<CurveSample> coverage;
  double max_angle = 0;
  for (const nlohmann::json& f : frames) {
    max_angle = std::max(max_angle, f["eye_angle_deg"].get<double>());
    if (f.contains("coverage") && f["coverage"].is_number())
      coverage.push_back({f["eye_angle_deg"].get<double>(), f["coverage"].get<double>()});
  }
  const auto angle_json = [](std::optional<double> a) {
    return a ? nlohmann::json(*a) : nlohmann::json();  // null: it never falls that far
  };
  nlohmann::json v = {{"kind", eye_path_kind_name(p.settings.eye_path.kind)},
                      {"frames", frames.size()},
                      {"max_angle_deg", max_angle},
                      {"centre_distance", centre_distance},
                      {"bounding_radius", bounding_radius}};
  if (coverage.empty()) return v;
  const auto first = std::min_element(
      coverage.begin(), coverage.end(),
      [](const CurveSample& a, const CurveSample& b) { return a.angle_deg < b.angle_deg; });
  v["coverage_at_placement"] = first->value;
  v["coverage_min"] =
      std::min_element(coverage.begin(), coverage.end(), [](const auto& a, const auto& b) {
        return a.value < b.value;
      })->value;
  v["coverage_drop_1pt_deg"] = angle_json(first_drop_angle(coverage, 0.01));
  v["coverage_drop_5pt_deg"] = angle_json(first_drop_angle(coverage, 0.05));
  return v;
}

double frame_ms(const nlohmann::json& frame) {
  return frame.at("capture_ms").get<double>() + frame.at("submit_ms").get<double>() +
         1e-6 * frame.at("ns_per_ray").get<double>() * frame.at("rays").get<double>();
}

nlohmann::json budget_summary(const Point& p, const nlohmann::json& frames) {
  double capture_ms = 0, exact_ms = 0, coverage = 0, error = 0;
  double worst_coverage = 1, worst_error = 0;
  size_t captures = 0, scored = 0;
  for (const nlohmann::json& f : frames) {
    captures += f["recaptured"].get<bool>();
    capture_ms += f["capture_ms"].get<double>();
    exact_ms += f["exact_bvh_ms"].get<double>() + f["exact_trace_ms"].get<double>();
    if (!f.contains("coverage") || !f["coverage"].is_number()) continue;  // no truth hits
    ++scored;
    coverage += f["coverage"].get<double>();
    // Over all the frame's truth hits, so a ray lost between captures counts as a miss.
    error += f["position_error_all_mean"].get<double>();
    worst_coverage = std::min(worst_coverage, f["coverage"].get<double>());
    worst_error = std::max(worst_error, f["position_error_all_mean"].get<double>());
  }
  const double n = double(std::max<size_t>(frames.size(), 1));
  const CapturePolicy policy = p.settings.impostor.capture_policy;
  nlohmann::json b = {{"policy", capture_policy_name(policy)},
                      {"frames", frames.size()},
                      {"captures", captures},
                      {"capture_ms_per_frame", capture_ms / n},
                      {"exact_ms_per_frame", exact_ms / n}};
  if (policy == CapturePolicy::kEveryK) b["every_k"] = p.settings.impostor.capture_every_k;
  if (policy == CapturePolicy::kOnError)
    b["on_error_texels"] = p.settings.impostor.capture_on_error_texels;
  if (scored == 0) return b;  // shares of nothing: left out, not 0
  b["coverage_mean"] = coverage / double(scored);
  b["coverage_worst"] = worst_coverage;
  b["position_error_all_mean"] = error / double(scored);
  b["position_error_all_worst"] = worst_error;
  return b;
}

}  // namespace occam
