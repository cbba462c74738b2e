#include "experiment/run/frame_summary.h"

#include <algorithm>
#include <optional>
#include <vector>

#include "metrics/eye_angle_curve.h"
#include "store/columns.h"

namespace occam {

namespace {

// A frame's keys are those of the point's metrics (its "metrics" object).
consteval std::string_view frame_key(const Column& c) {
  return key_in(c, "metrics.");
}
consteval std::string_view view_key(const Column& c) {
  return key_in(c, "view.");
}
consteval std::string_view budget_key(const Column& c) {
  return key_in(c, "budget.");
}

constexpr std::string_view kCoverage = frame_key(column::kMetricsCoverage);
constexpr std::string_view kEyeAngle = frame_key(column::kMetricsEyeAngleDeg);
constexpr std::string_view kCaptureMs = frame_key(column::kMetricsCaptureMs);
constexpr std::string_view kPositionError = frame_key(column::kMetricsPositionErrorAllMean);

double number(const nlohmann::json& frame, std::string_view key) {
  return frame.at(key).get<double>();
}

bool scored(const nlohmann::json& frame) {  // a frame with truth hits
  return frame.contains(kCoverage) && frame.at(kCoverage).is_number();
}

}  // namespace

nlohmann::json frame_json(const Frame& frame, size_t index, nlohmann::json metrics,
                          double capture_ms, double exact_bvh_ms, double exact_trace_ms) {
  const bool recaptured = frame.capture_frame == index;
  metrics[frame_key(column::kMetricsFrame)] = index;
  metrics[frame_key(column::kMetricsEye)] = {frame.eye.x, frame.eye.y, frame.eye.z};
  metrics[kEyeAngle] = frame.angle_deg;
  metrics[frame_key(column::kMetricsEyeDistanceRatio)] = frame.distance_ratio;
  metrics[frame_key(column::kMetricsCaptureFrame)] = frame.capture_frame;
  metrics[frame_key(column::kMetricsRecaptured)] = recaptured;
  metrics[kCaptureMs] = recaptured ? capture_ms : 0.0;
  metrics[frame_key(column::kMetricsFrameMs)] = frame_ms(metrics);
  metrics[frame_key(column::kMetricsExactBvhMs)] = exact_bvh_ms;
  metrics[frame_key(column::kMetricsExactTraceMs)] = exact_trace_ms;
  return metrics;
}

nlohmann::json view_summary(const Point& p, const nlohmann::json& frames, double centre_distance,
                            double bounding_radius) {
  std::vector<CurveSample> coverage;
  double max_angle = 0;
  for (const nlohmann::json& f : frames) {
    max_angle = std::max(max_angle, number(f, kEyeAngle));
    if (scored(f)) coverage.push_back({number(f, kEyeAngle), number(f, kCoverage)});
  }
  const auto angle_json = [](std::optional<double> a) {
    return a ? nlohmann::json(*a) : nlohmann::json();  // null: it never falls that far
  };
  nlohmann::json v = {{view_key(column::kViewKind), eye_path_kind_name(p.settings.eye_path.kind)},
                      {view_key(column::kViewFrames), frames.size()},
                      {view_key(column::kViewMaxAngleDeg), max_angle},
                      {view_key(column::kViewCentreDistance), centre_distance},
                      {view_key(column::kViewBoundingRadius), bounding_radius}};
  if (coverage.empty()) return v;
  const auto first = std::min_element(
      coverage.begin(), coverage.end(),
      [](const CurveSample& a, const CurveSample& b) { return a.angle_deg < b.angle_deg; });
  v[view_key(column::kViewCoverageAtPlacement)] = first->value;
  v[view_key(column::kViewCoverageMin)] =
      std::min_element(coverage.begin(), coverage.end(), [](const auto& a, const auto& b) {
        return a.value < b.value;
      })->value;
  v[view_key(column::kViewCoverageDrop1ptDeg)] = angle_json(first_drop_angle(coverage, 0.01));
  v[view_key(column::kViewCoverageDrop5ptDeg)] = angle_json(first_drop_angle(coverage, 0.05));
  return v;
}

double frame_ms(const nlohmann::json& frame) {
  return number(frame, kCaptureMs) + number(frame, frame_key(column::kMetricsSubmitMs)) +
         1e-6 * number(frame, frame_key(column::kMetricsNsPerRay)) *
             number(frame, frame_key(column::kMetricsRays));
}

nlohmann::json budget_summary(const Point& p, const nlohmann::json& frames) {
  double capture_ms = 0, exact_ms = 0, coverage = 0, error = 0;
  double worst_coverage = 1, worst_error = 0;
  size_t captures = 0, counted = 0;
  for (const nlohmann::json& f : frames) {
    captures += f.at(frame_key(column::kMetricsRecaptured)).get<bool>();
    capture_ms += number(f, kCaptureMs);
    exact_ms += number(f, frame_key(column::kMetricsExactBvhMs)) +
                number(f, frame_key(column::kMetricsExactTraceMs));
    if (!scored(f)) continue;
    ++counted;
    coverage += number(f, kCoverage);
    // Over all the frame's truth hits, so a ray lost between captures counts as a miss.
    error += number(f, kPositionError);
    worst_coverage = std::min(worst_coverage, number(f, kCoverage));
    worst_error = std::max(worst_error, number(f, kPositionError));
  }
  const double n = double(std::max<size_t>(frames.size(), 1));
  const CapturePolicy policy = p.settings.impostor.capture_policy;
  nlohmann::json b = {{budget_key(column::kBudgetPolicy), capture_policy_name(policy)},
                      {budget_key(column::kBudgetFrames), frames.size()},
                      {budget_key(column::kBudgetCaptures), captures},
                      {budget_key(column::kBudgetCaptureMsPerFrame), capture_ms / n},
                      {budget_key(column::kBudgetExactMsPerFrame), exact_ms / n}};
  if (policy == CapturePolicy::kEveryK)
    b[budget_key(column::kBudgetEveryK)] = p.settings.impostor.capture_every_k;
  if (policy == CapturePolicy::kOnError)
    b[budget_key(column::kBudgetOnErrorTexels)] = p.settings.impostor.capture_on_error_texels;
  if (counted == 0) return b;  // shares of nothing: left out, not 0
  b[budget_key(column::kBudgetCoverageMean)] = coverage / double(counted);
  b[budget_key(column::kBudgetCoverageWorst)] = worst_coverage;
  b[budget_key(column::kBudgetPositionErrorAllMean)] = error / double(counted);
  b[budget_key(column::kBudgetPositionErrorAllWorst)] = worst_error;
  return b;
}

}  // namespace occam
