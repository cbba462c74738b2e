#include "metrics/metrics_json.h"

namespace occam {

nlohmann::json to_json(const MethodMetrics& m) {
  nlohmann::json reasons;
  for (int r = 0; r < kEndReasonCount; ++r)
    reasons[std::string(end_reason_name(EndReason(r)))] = m.end_reasons[size_t(r)];
  return {{"method", m.method},
          {"timer", m.timer},
          {"rays", m.rays},
          {"truth_hits", m.truth_hits},
          {"hits", m.hits},
          {"coverage", m.coverage},
          {"band_coverage", m.band_coverage},
          {"hidden_coverage", m.hidden_coverage},
          {"false_hit_rate", m.false_hit_rate},
          {"wrong_surface_rate", m.wrong_surface_rate},
          {"t_error_mean", m.t_error_mean},
          {"position_error_mean", m.position_error_mean},
          {"position_error_p95", m.position_error_p95},
          {"angle_error_deg_mean", m.angle_error_deg_mean},
          {"normal_error_deg_mean", m.normal_error_deg_mean},
          {"pixel_error_mean", m.pixel_error_mean},
          {"pixel_error_p95", m.pixel_error_p95},
          {"image_rmse", m.image_rmse},
          {"image_psnr_db", m.image_psnr_db},
          {"steps_mean", m.steps_mean},
          {"steps_p95", m.steps_p95},
          {"steps_max", m.steps_max},
          {"end_reasons", reasons},
          {"time_ms", m.time_ms},
          {"ns_per_ray", m.ns_per_ray}};
}

}  // namespace occam
