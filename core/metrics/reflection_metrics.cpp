#include "metrics/reflection_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "capture/impostor_compare.h"
#include "intersect/environment_map.h"
#include "scene/shading.h"

namespace occam {
namespace {

constexpr double kWrongSurface = 0.02;  // bounding radii: farther than this is a wrong surface

double angle_deg(const glm::dvec3& a, const glm::dvec3& b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (la == 0 || lb == 0) return 0;
  return std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

// Texels within `k` texels of a coverage change: the impostor's silhouette band.
std::vector<uint8_t> silhouette_band(const ImpostorImage& im, int k) {
  std::vector<uint8_t> band(im.size(), 0);
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const bool c = im.covered(size_t(y) * im.width + x);
      for (int dy = -k; dy <= k && !band[size_t(y) * im.width + x]; ++dy)
        for (int dx = -k; dx <= k; ++dx) {
          const int nx = x + dx, ny = y + dy;
          const bool nc = nx >= 0 && ny >= 0 && nx < im.width && ny < im.height &&
                          im.covered(size_t(ny) * im.width + nx);
          if (nc != c) {
            band[size_t(y) * im.width + x] = 1;
            break;
          }
        }
    }
  return band;
}

}  // namespace

TexelSource texel_source(const ImpostorImage& image) {
  return {[&image](uint32_t t) { return glm::vec3(image.colour[t]); },
          [&image](uint32_t t) { return glm::vec3(image.normal[t]); },
          [&image](uint32_t t) { return image.object[t]; }};
}

TexelSource texel_source(const EnvironmentMap& map) {
  return {[&map](uint32_t t) { return glm::vec3(map.colour(t)); },
          [&map](uint32_t t) { return glm::vec3(map.normal(t)); },
          [&map](uint32_t t) { return map.object(t); }};
}

std::vector<glm::vec3> truth_image(const ReferenceView& ref) {
  std::vector<glm::vec3> img(size_t(ref.rays.width) * ref.rays.height, glm::vec3(0.0f));
  for (size_t i = 0; i < ref.rays.rays.size(); ++i)
    if (ref.truth[i].hit())
      img[ref.rays.pixel[i]] =
          shade(ref.scene.objects[ref.truth[i].object].albedo, ref.truth[i].normal);
  return img;
}

MethodMetrics evaluate(const ReferenceView& ref, const std::string& method,
                       std::span<const RayOutcome> outcomes, const TexelSource& texels) {
  MethodMetrics m;
  m.method = method;
  m.rays = outcomes.size();
  const size_t eye_pixels = size_t(ref.rays.width) * ref.rays.height;
  m.image.assign(eye_pixels, glm::vec3(0.0f));
  m.position_error.assign(eye_pixels, 0.0f);
  const std::vector<uint8_t> band = silhouette_band(ref.impostor, ref.band_px);
  const std::vector<glm::vec3> truth = truth_image(ref);
  const double r = ref.bounding_radius;

  size_t covered = 0, band_covered = 0, hidden_covered = 0, false_hits = 0, wrong = 0, both = 0;
  std::vector<double> position_errors, pixel_errors, steps;
  double t_sum = 0, angle_sum = 0, normal_sum = 0, squared = 0;
  for (size_t i = 0; i < outcomes.size(); ++i) {
    const RayOutcome& o = outcomes[i];
    const Hit& gt = ref.truth[i];
    const Ray& ray = ref.rays.rays[i];
    ++m.end_reasons[size_t(o.reason)];
    steps.push_back(o.steps);
    m.hits += o.hit();
    if (o.hit()) m.image[ref.rays.pixel[i]] = texels.colour(o.texel);
    const glm::vec3 d = m.image[ref.rays.pixel[i]] - truth[ref.rays.pixel[i]];
    squared += glm::dot(d, d) / 3.0;
    if (!gt.hit()) {
      false_hits += o.hit();
      continue;
    }
    ++m.truth_hits;
    const glm::vec3 x_gt = glm::vec3(ray.origin + gt.t * ray.direction);
    // Where the truth lies in the impostor: in the silhouette band, or hidden from its camera.
    bool in_band = false, hidden = true;
    if (const auto ip = ref.impostor_camera.project(x_gt)) {
      const int x = int(ip->pixel.x), y = int(ip->pixel.y);
      if (x >= 0 && y >= 0 && x < ref.impostor.width && y < ref.impostor.height) {
        const size_t t = size_t(y) * ref.impostor.width + x;
        in_band = band[t];
        hidden = !ref.impostor.covered(t) || ref.impostor.depth[t] < ip->depth - float(0.02 * r);
      }
    }
    m.band_truth_hits += in_band;
    m.hidden_truth_hits += hidden;
    if (!o.hit()) continue;
    ++covered;
    band_covered += in_band;
    hidden_covered += hidden;
    ++both;
    const double err = glm::distance(glm::dvec3(o.position), glm::dvec3(x_gt)) / r;
    position_errors.push_back(err);
    m.position_error[ref.rays.pixel[i]] = float(err);
    wrong += err > kWrongSurface || texels.object(o.texel) != gt.object + 1;
    t_sum += std::abs(double(glm::distance(glm::vec3(ray.origin), o.position)) - gt.t) / r;
    angle_sum += angle_deg(glm::dvec3(o.position) - ray.origin, glm::dvec3(x_gt) - ray.origin);
    normal_sum += std::min(angle_deg(texels.normal(o.texel), gt.normal),
                           angle_deg(-texels.normal(o.texel), gt.normal));
    const auto pa = ref.impostor_camera.project(o.position), pb = ref.impostor_camera.project(x_gt);
    if (pa && pb) pixel_errors.push_back(glm::distance(pa->pixel, pb->pixel));
  }
  auto ratio = [](size_t a, size_t b) { return b ? double(a) / double(b) : 0.0; };
  m.coverage = ratio(covered, m.truth_hits);
  m.band_coverage = ratio(band_covered, m.band_truth_hits);
  m.hidden_coverage = ratio(hidden_covered, m.hidden_truth_hits);
  m.false_hit_rate = ratio(false_hits, m.hits);
  m.wrong_surface_rate = ratio(wrong, both);
  m.both_hit = both;
  if (both) {
    m.t_error_mean = t_sum / double(both);
    m.angle_error_deg_mean = angle_sum / double(both);
    m.normal_error_deg_mean = normal_sum / double(both);
    double sum = 0;
    for (double e : position_errors) sum += e;
    m.position_error_mean = sum / double(both);
    m.position_error_p95 = quantile(position_errors, 0.95);
  }
  if (!pixel_errors.empty()) {
    double sum = 0;
    for (double e : pixel_errors) sum += e;
    m.pixel_error_mean = sum / double(pixel_errors.size());
    m.pixel_error_p95 = quantile(pixel_errors, 0.95);
  }
  m.image_rmse = outcomes.empty() ? 0.0 : std::sqrt(squared / double(outcomes.size()));
  m.image_psnr_db = m.image_rmse > 0 ? 20.0 * std::log10(1.0 / m.image_rmse) : 99.0;
  if (!steps.empty()) {
    double sum = 0;
    for (double s : steps) sum += s;
    m.steps_mean = sum / double(steps.size());
    m.steps_p95 = quantile(steps, 0.95);
    m.steps_max = *std::max_element(steps.begin(), steps.end());
  }
  return m;
}

}  // namespace occam
