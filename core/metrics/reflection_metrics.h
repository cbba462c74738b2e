#pragma once
// How well an intersection method answers the secondary rays, measured against Embree's ground
// truth (definitions: docs/metrics.md). One MethodMetrics per method and impostor.
#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cameras/camera.h"
#include "impostor/impostor_image.h"
#include "intersect/method.h"
#include "math/ray.h"
#include "metrics/hidden_credit.h"
#include "metrics/reference_set.h"
#include "reflect/secondary_rays.h"
#include "scene/scene.h"

namespace occam {

class EnvironmentMap;

// Reads what an outcome's texel holds (impostor texel, or envmap face texel).
struct TexelSource {
  std::function<glm::vec3(uint32_t)> colour;
  std::function<glm::vec3(uint32_t)> normal;
  std::function<uint32_t(uint32_t)> object;  // object index + 1
  // The triangle in the scene's merged mesh (scene/triangle_offsets.h); kNoTriangle where the
  // source stores none (an environment map).
  std::function<uint32_t(uint32_t)> triangle;
  static constexpr uint32_t kNoTriangle = 0xffffffffu;
};
TexelSource texel_source(const ImpostorImage& image);
TexelSource texel_source(
    const EnvironmentMap& map);  // texel ids as EnvironmentMap::lookup writes them

struct ReferenceView {
  const SecondaryRays& rays;
  const std::vector<Hit>& truth;  // Embree, per ray, against the impostored objects only
  const Scene& scene;
  // The scene's one reference: band, hidden set and pixel error, the same for every camera.
  const ReferenceSet& reference;
  double bounding_radius;
  double hit_tolerance;  // world units: a hit farther than this from the truth is not covered
};

struct MethodMetrics {
  std::string method;
  size_t rays = 0, truth_hits = 0, hits = 0;
  size_t band_truth_hits = 0, hidden_truth_hits = 0;  // from the scene's reference
  size_t truth_misses = 0;  // rays - truth_hits: false_hit_rate's denominator
  size_t both_hit = 0;  // rays the truth and the method both hit, anywhere: hit_rate's numerator
  // Of the truth hits: within the tolerance on the truth's object, or hit but not covered; so
  // truth_hits = covered + wrong_surfaces + the truth hits missed. Hidden ones are covered only
  // from behind the occluder too (hidden_credit).
  size_t covered = 0, band_covered = 0, hidden_covered = 0;
  size_t false_hits = 0, wrong_surfaces = 0;
  double hit_tolerance = 0;  // world units
  double coverage = 0, band_coverage = 0, hidden_coverage = 0, hit_rate = 0;
  double false_hit_rate = 0, wrong_surface_rate = 0;  // over truth_misses, over truth_hits
  // Over the rays both hit; undefined where there are none (no ray answered, nothing measured).
  std::optional<double> t_error_mean, position_error_mean, position_error_p95;  // bounding radii
  std::optional<double> angle_error_deg_mean, normal_error_deg_mean;
  std::optional<double> pixel_error_mean, pixel_error_p95;  // reprojected into the reference
  // Over every ray the truth hits, a miss scoring its penalty (metrics/miss_penalty.h);
  // undefined where the truth hits nothing.
  std::optional<double> t_error_all_mean, position_error_all_mean, position_error_all_p95;
  std::optional<double> angle_error_all_deg_mean, normal_error_all_deg_mean;
  std::optional<double> pixel_error_all_mean, pixel_error_all_p95;
  double image_rmse = 0, image_psnr_db = 0;
  double steps_mean = 0, steps_p95 = 0, steps_max = 0;
  double cells_mean = 0, cells_p95 = 0, cells_max = 0;  // texels and pyramid cells read
  std::array<size_t, kEndReasonCount> end_reasons{};
  // The intersection only: one call's time on the rays, and per ray the slope of time against
  // batch size (intersect/marginal_cost.h) with the fixed part apart, each by `timer`.
  double time_ms = 0, ns_per_ray = 0, submit_ms = 0;
  size_t timed_rays = 0;  // rays in the largest batch the slope was fitted over; 0: one call
  // Tracing the same rays exactly (Embree) per ray, over ns_per_ray; 0 where not measured.
  double speedup_vs_exact = 0;
  std::string timer;             // "vulkan submit-to-fence" or "cpu steady clock"
  std::vector<glm::vec3> image;  // the reflection image (eye resolution), black where missed
  // Per eye pixel, bounding radii; kNoPositionError where the truth and the method did not both
  // hit.
  std::vector<float> position_error;
  static constexpr float kNoPositionError = -1.0f;
  // Per ray, the object the method's hit lies on (object index + 1; 0 where it misses).
  std::vector<uint32_t> hit_object;
  HiddenCredit hidden_credit;  // per ray, which hidden truth points an answer may be credited for
};

MethodMetrics evaluate(const ReferenceView& ref, const std::string& method,
                       std::span<const RayOutcome> outcomes, const TexelSource& texels);

// The ground-truth reflection image at eye resolution.
std::vector<glm::vec3> truth_image(const ReferenceView& ref);

}  // namespace occam
