#include "metrics/reflection_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "intersect/environment_map.h"
#include "metrics/error_samples.h"
#include "metrics/impostor_compare.h"
#include "metrics/miss_penalty.h"
#include "scene/shading.h"

namespace occam {
namespace {

double angle_deg(const glm::dvec3& a, const glm::dvec3& b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (la == 0 || lb == 0) return 0;
  return std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

// Mean, 95th percentile and maximum of per-ray counts (steps, cells); zeros for no rays.
void summarize_counts(const std::vector<double>& counts, double& mean, double& p95, double& max) {
  if (counts.empty()) return;
  const ErrorSummary summary = summarize(counts);
  mean = *summary.mean;
  p95 = *summary.p95;
  max = *std::max_element(counts.begin(), counts.end());
}

}  // namespace

TexelSource texel_source(const ImpostorImage& image) {
  return {[&image](uint32_t t) { return glm::vec3(image.colour[t]); },
          [&image](uint32_t t) { return glm::vec3(image.normal[t]); },
          [&image](uint32_t t) { return image.object[t]; },
          [&image](uint32_t t) { return image.triangle[t]; }};
}

TexelSource texel_source(const EnvironmentMap& map) {
  return {[&map](uint32_t t) { return glm::vec3(map.colour(t)); },
          [&map](uint32_t t) { return glm::vec3(map.normal(t)); },
          [&map](uint32_t t) { return map.object(t); },
          [](uint32_t) { return TexelSource::kNoTriangle; }};
}

std::vector<glm::vec3> truth_image(const ReferenceView& ref) {
  std::vector<glm::vec3> img(size_t(ref.rays.width) * ref.rays.height, glm::vec3(0.0f));
  for (size_t i = 0; i < ref.rays.rays.size(); ++i)
    if (ref.truth[i].hit())
      img[ref.rays.pixel[i]] =
          shade(ref.scene.objects[ref.truth[i].object].albedo, ref.truth[i].normal);
  return img;
}

namespace {

// What evaluate gathers ray by ray, before its means and percentiles.
struct RaySamples {
  size_t both = 0;  // rays the truth and the method both hit
  std::vector<double> steps, cells;
  ErrorSamples t_errors, position_errors, angle_errors, normal_errors, pixel_errors;
  double squared = 0;  // the image's squared error, summed over the rays
};

// Ray `i`, which the truth and the method both hit at `x_gt` and `o`: covered or a wrong surface,
// and its errors.
void score_both_hit(const ReferenceView& ref, const TexelSource& texels, size_t i,
                    const RayOutcome& o, const glm::dvec3& x_gt, double angle_penalty,
                    double pixel_cap, MethodMetrics& m, RaySamples& s) {
  const Hit& gt = ref.truth[i];
  const Ray& ray = ref.rays.rays[i];
  const double r = ref.bounding_radius;
  ++s.both;
  const double distance = glm::distance(glm::dvec3(o.position), x_gt);
  // The one threshold: a hit is covered or, landing elsewhere, a wrong surface, never both.
  if (distance <= ref.hit_tolerance && m.hit_object[i] == gt.object + 1) {
    ++m.covered;
    m.band_covered += bool(ref.reference.in_band[i]);
    m.hidden_covered += ref.reference.hidden[i] && m.hidden_credit.credited(i);
  } else {
    ++m.wrong_surfaces;
  }
  const double err = distance / r;
  s.position_errors.hit(err, kMissPositionPenaltyRadii);
  m.position_error[ref.rays.pixel[i]] = float(err);
  s.t_errors.hit(std::abs(double(glm::distance(glm::vec3(ray.origin), o.position)) - gt.t) / r,
                 kMissTPenaltyRadii);
  s.angle_errors.hit(angle_deg(glm::dvec3(o.position) - ray.origin, x_gt - ray.origin),
                     angle_penalty);
  s.normal_errors.hit(std::min(angle_deg(texels.normal(o.texel), gt.normal),
                               angle_deg(-texels.normal(o.texel), gt.normal)),
                      kMissNormalPenaltyDeg);
  const Camera<double>& camera = *ref.reference.camera;
  const auto pa = camera.project(glm::dvec3(o.position)), pb = camera.project(x_gt);
  if (pa && pb)
    s.pixel_errors.hit(glm::distance(pa->pixel, pb->pixel), pixel_cap);
  else  // a point the reference does not see has no pixel error: scored as a miss
    s.pixel_errors.miss(pixel_cap);
}

// Ray `i` of the method: its counts, its pixel of the image, and against the truth its errors.
void score_ray(const ReferenceView& ref, const TexelSource& texels,
               const std::vector<glm::vec3>& truth, size_t i, const RayOutcome& o, double pixel_cap,
               MethodMetrics& m, RaySamples& s) {
  const Hit& gt = ref.truth[i];
  const Ray& ray = ref.rays.rays[i];
  ++m.end_reasons[size_t(o.reason)];
  s.steps.push_back(o.steps);
  s.cells.push_back(o.cells);
  m.hits += o.hit();
  if (o.hit()) m.image[ref.rays.pixel[i]] = texels.colour(o.texel);
  if (o.hit()) m.hit_object[i] = texels.object(o.texel);
  const glm::vec3 d = m.image[ref.rays.pixel[i]] - truth[ref.rays.pixel[i]];
  s.squared += glm::dot(d, d) / 3.0;
  if (!gt.hit()) {
    m.false_hits += o.hit();
    return;
  }
  ++m.truth_hits;
  const glm::dvec3 x_gt = ray.origin + gt.t * ray.direction;
  // Where the truth lies in the scene's reference: in its band, or hidden from its centre.
  const bool in_band = ref.reference.in_band[i], hidden = ref.reference.hidden[i];
  m.band_truth_hits += in_band;
  m.hidden_truth_hits += hidden;
  const double angle_penalty =
      miss_angle_penalty_deg(ref.bounding_radius, glm::distance(x_gt, ray.origin));
  if (o.hit()) return score_both_hit(ref, texels, i, o, x_gt, angle_penalty, pixel_cap, m, s);
  s.t_errors.miss(kMissTPenaltyRadii);
  s.position_errors.miss(kMissPositionPenaltyRadii);
  s.angle_errors.miss(angle_penalty);
  s.normal_errors.miss(kMissNormalPenaltyDeg);
  s.pixel_errors.miss(pixel_cap);
}

void set_shares(MethodMetrics& m, size_t both) {
  auto ratio = [](size_t a, size_t b) { return b ? double(a) / double(b) : 0.0; };
  m.truth_misses = m.rays - m.truth_hits;
  m.coverage = ratio(m.covered, m.truth_hits);
  m.hit_rate = ratio(both, m.truth_hits);
  m.band_coverage = ratio(m.band_covered, m.band_truth_hits);
  m.hidden_coverage = ratio(m.hidden_covered, m.hidden_truth_hits);
  // The same denominators for every camera and method of the scene: its rays, not the hits.
  m.false_hit_rate = ratio(m.false_hits, m.truth_misses);
  m.wrong_surface_rate = ratio(m.wrong_surfaces, m.truth_hits);
  m.both_hit = both;
}

// Means and percentiles of the errors; the all-rays pixel error only where misses have a penalty.
void set_error_summaries(MethodMetrics& m, const RaySamples& s, bool pixel_penalty) {
  const auto position = summarize(s.position_errors.hits);
  const auto position_all = summarize(s.position_errors.all);
  const auto pixel = summarize(s.pixel_errors.hits);
  const auto pixel_all = pixel_penalty ? summarize(s.pixel_errors.all) : ErrorSummary{};
  // Means alone where no percentile is reported: a percentile sorts a copy of every ray's error.
  m.t_error_mean = mean_of(s.t_errors.hits);
  m.t_error_all_mean = mean_of(s.t_errors.all);
  m.position_error_mean = position.mean;
  m.position_error_p95 = position.p95;
  m.position_error_all_mean = position_all.mean;
  m.position_error_all_p95 = position_all.p95;
  m.angle_error_deg_mean = mean_of(s.angle_errors.hits);
  m.angle_error_all_deg_mean = mean_of(s.angle_errors.all);
  m.normal_error_deg_mean = mean_of(s.normal_errors.hits);
  m.normal_error_all_deg_mean = mean_of(s.normal_errors.all);
  m.pixel_error_mean = pixel.mean;
  m.pixel_error_p95 = pixel.p95;
  m.pixel_error_all_mean = pixel_all.mean;
  m.pixel_error_all_p95 = pixel_all.p95;
}

}  // namespace

MethodMetrics evaluate(const ReferenceView& ref, const std::string& method,
                       std::span<const RayOutcome> outcomes, const TexelSource& texels) {
  MethodMetrics m;
  m.method = method;
  m.rays = outcomes.size();
  const size_t eye_pixels = size_t(ref.rays.width) * ref.rays.height;
  m.image.assign(eye_pixels, glm::vec3(0.0f));
  m.position_error.assign(eye_pixels, MethodMetrics::kNoPositionError);
  m.hit_tolerance = ref.hit_tolerance;
  const std::vector<glm::vec3> truth = truth_image(ref);
  m.hidden_credit = hidden_credit(ref.reference, ref.scene, ref.truth, outcomes, texels);
  // Without a texel footprint no radius converts to pixels: the all-rays pixel error stays
  // undefined.
  const std::optional<double> pixel_penalty =
      miss_pixel_penalty(ref.bounding_radius, ref.reference.texel_footprint);
  RaySamples s;
  m.hit_object.assign(outcomes.size(), 0);
  for (size_t i = 0; i < outcomes.size(); ++i)
    score_ray(ref, texels, truth, i, outcomes[i], pixel_penalty.value_or(0.0), m, s);
  set_shares(m, s.both);
  set_error_summaries(m, s, pixel_penalty.has_value());
  m.image_rmse = outcomes.empty() ? 0.0 : std::sqrt(s.squared / double(outcomes.size()));
  m.image_psnr_db = m.image_rmse > 0 ? 20.0 * std::log10(1.0 / m.image_rmse) : 99.0;
  summarize_counts(s.steps, m.steps_mean, m.steps_p95, m.steps_max);
  summarize_counts(s.cells, m.cells_mean, m.cells_p95, m.cells_max);
  return m;
}

}  // namespace occam
