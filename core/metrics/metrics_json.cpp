#include "metrics/metrics_json.h"

#include <string_view>

#include "store/columns.h"

namespace occam {
namespace {

consteval std::string_view key(const Column& column) {
  return key_in(column, "metrics.");
}

}  // namespace

nlohmann::json to_json(const MethodMetrics& m) {
  nlohmann::json reasons;
  for (int r = 0; r < kEndReasonCount; ++r)
    reasons[std::string(end_reason_name(EndReason(r)))] = m.end_reasons[size_t(r)];
  // A share over nothing is not a number: null (n/a in tables), never 0% and never NaN.
  const auto share = [](double value, size_t denominator) {
    return denominator ? nlohmann::json(value) : nlohmann::json();
  };
  const auto defined = [](const std::optional<double>& value) {
    return value ? nlohmann::json(*value) : nlohmann::json();
  };
  nlohmann::json j = {
      {key(column::kMetricsMethod), m.method},
      {key(column::kMetricsRays), m.rays},
      {key(column::kMetricsTruthHits), m.truth_hits},
      {key(column::kMetricsTruthMisses), m.truth_misses},
      {key(column::kMetricsBandTruthHits), m.band_truth_hits},
      {key(column::kMetricsHiddenTruthHits), m.hidden_truth_hits},
      {key(column::kMetricsHits), m.hits},
      {key(column::kMetricsBothHit), m.both_hit},
      {key(column::kMetricsCovered), m.covered},
      {key(column::kMetricsBandCovered), m.band_covered},
      {key(column::kMetricsHiddenCovered), m.hidden_covered},
      {key(column::kMetricsFalseHits), m.false_hits},
      {key(column::kMetricsWrongSurfaces), m.wrong_surfaces},
      {key(column::kMetricsHitToleranceWorld), m.hit_tolerance},
      {key(column::kMetricsCoverage), share(m.coverage, m.truth_hits)},
      {key(column::kMetricsHitRate), share(m.hit_rate, m.truth_hits)},
      {key(column::kMetricsBandCoverage), share(m.band_coverage, m.band_truth_hits)},
      {key(column::kMetricsHiddenCoverage), share(m.hidden_coverage, m.hidden_truth_hits)},
      {key(column::kMetricsFalseHitRate), share(m.false_hit_rate, m.truth_misses)},
      {key(column::kMetricsWrongSurfaceRate), share(m.wrong_surface_rate, m.truth_hits)},
      // Errors of no rays are undefined: null, never 0 (a perfect score).
      {key(column::kMetricsTErrorMean), defined(m.t_error_mean)},
      {key(column::kMetricsTErrorAllMean), defined(m.t_error_all_mean)},
      {key(column::kMetricsPositionErrorMean), defined(m.position_error_mean)},
      {key(column::kMetricsPositionErrorP95), defined(m.position_error_p95)},
      {key(column::kMetricsPositionErrorAllMean), defined(m.position_error_all_mean)},
      {key(column::kMetricsPositionErrorAllP95), defined(m.position_error_all_p95)},
      {key(column::kMetricsAngleErrorDegMean), defined(m.angle_error_deg_mean)},
      {key(column::kMetricsAngleErrorAllDegMean), defined(m.angle_error_all_deg_mean)},
      {key(column::kMetricsNormalErrorDegMean), defined(m.normal_error_deg_mean)},
      {key(column::kMetricsNormalErrorAllDegMean), defined(m.normal_error_all_deg_mean)},
      {key(column::kMetricsPixelErrorMean), defined(m.pixel_error_mean)},
      {key(column::kMetricsPixelErrorP95), defined(m.pixel_error_p95)},
      {key(column::kMetricsPixelErrorAllMean), defined(m.pixel_error_all_mean)},
      {key(column::kMetricsPixelErrorAllP95), defined(m.pixel_error_all_p95)},
      {key(column::kMetricsImageRmse), m.image_rmse},
      // With nothing to reflect, both images are black: a PSNR would be made up.
      {key(column::kMetricsImagePsnrDb), share(m.image_psnr_db, m.truth_hits)},
      {key(column::kMetricsStepsMean), m.steps_mean},
      {key(column::kMetricsStepsP95), m.steps_p95},
      {key(column::kMetricsStepsMax), uint64_t(m.steps_max)},  // a count: most steps of one ray
      {key(column::kMetricsCellsMean), m.cells_mean},
      {key(column::kMetricsCellsP95), m.cells_p95},
      {key(column::kMetricsCellsMax), uint64_t(m.cells_max)},
      {"end_reasons", reasons}};
  j.update(timing_json(m));
  return j;
}

nlohmann::json timing_json(const MethodMetrics& m) {
  // 0 is a speedup not measured (either time missing): null, as a share of nothing.
  const nlohmann::json speedup =
      m.speedup_vs_exact > 0 ? nlohmann::json(m.speedup_vs_exact) : nlohmann::json();
  return {{key(column::kMetricsTimer), m.timer},
          {key(column::kMetricsTimeMs), m.time_ms},
          {key(column::kMetricsNsPerRay), m.ns_per_ray},
          {key(column::kMetricsSubmitMs), m.submit_ms},
          {key(column::kMetricsTimedRays), m.timed_rays},
          {key(column::kMetricsSpeedupVsExact), speedup}};
}

}  // namespace occam
