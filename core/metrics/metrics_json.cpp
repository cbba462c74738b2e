#include "metrics/metrics_json.h"

namespace occam {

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
  nlohmann::json j = {{"method", m.method},
                      {"rays", m.rays},
                      {"truth_hits", m.truth_hits},
                      {"truth_misses", m.truth_misses},
                      {"band_truth_hits", m.band_truth_hits},
                      {"hidden_truth_hits", m.hidden_truth_hits},
                      {"hits", m.hits},
                      {"both_hit", m.both_hit},
                      {"covered", m.covered},
                      {"band_covered", m.band_covered},
                      {"hidden_covered", m.hidden_covered},
                      {"false_hits", m.false_hits},
                      {"wrong_surfaces", m.wrong_surfaces},
                      {"hit_tolerance_world", m.hit_tolerance},
                      {"coverage", share(m.coverage, m.truth_hits)},
                      {"hit_rate", share(m.hit_rate, m.truth_hits)},
                      {"band_coverage", share(m.band_coverage, m.band_truth_hits)},
                      {"hidden_coverage", share(m.hidden_coverage, m.hidden_truth_hits)},
                      {"false_hit_rate", share(m.false_hit_rate, m.truth_misses)},
                      {"wrong_surface_rate", share(m.wrong_surface_rate, m.truth_hits)},
                      // Errors of no rays are undefined: null, never 0 (a perfect score).
                      {"t_error_mean", defined(m.t_error_mean)},
                      {"t_error_all_mean", defined(m.t_error_all_mean)},
                      {"position_error_mean", defined(m.position_error_mean)},
                      {"position_error_p95", defined(m.position_error_p95)},
                      {"position_error_all_mean", defined(m.position_error_all_mean)},
                      {"position_error_all_p95", defined(m.position_error_all_p95)},
                      {"angle_error_deg_mean", defined(m.angle_error_deg_mean)},
                      {"angle_error_all_deg_mean", defined(m.angle_error_all_deg_mean)},
                      {"normal_error_deg_mean", defined(m.normal_error_deg_mean)},
                      {"normal_error_all_deg_mean", defined(m.normal_error_all_deg_mean)},
                      {"pixel_error_mean", defined(m.pixel_error_mean)},
                      {"pixel_error_p95", defined(m.pixel_error_p95)},
                      {"pixel_error_all_mean", defined(m.pixel_error_all_mean)},
                      {"pixel_error_all_p95", defined(m.pixel_error_all_p95)},
                      {"image_rmse", m.image_rmse},
                      // With nothing to reflect, both images are black: a PSNR would be made up.
                      {"image_psnr_db", share(m.image_psnr_db, m.truth_hits)},
                      {"steps_mean", m.steps_mean},
                      {"steps_p95", m.steps_p95},
                      {"steps_max", uint64_t(m.steps_max)},  // a count: most steps of one ray
                      {"cells_mean", m.cells_mean},
                      {"cells_p95", m.cells_p95},
                      {"cells_max", uint64_t(m.cells_max)},
                      {"end_reasons", reasons}};
  j.update(timing_json(m));
  return j;
}

nlohmann::json timing_json(const MethodMetrics& m) {
  // 0 is a speedup not measured (either time missing): null, as a share of nothing.
  const nlohmann::json speedup =
      m.speedup_vs_exact > 0 ? nlohmann::json(m.speedup_vs_exact) : nlohmann::json();
  return {{"timer", m.timer},         {"time_ms", m.time_ms},       {"ns_per_ray", m.ns_per_ray},
          {"submit_ms", m.submit_ms}, {"timed_rays", m.timed_rays}, {"speedup_vs_exact", speedup}};
}

}  // namespace occam
