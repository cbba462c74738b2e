#pragma once
// How well an intersection method answers the secondary rays, measured against Embree's ground
// truth (definitions: research notes section 6.2). One MethodMetrics per method and impostor.
#include <array>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "cameras/camera.h"
#include "groundtruth/ray.h"
#include "impostor/impostor_image.h"
#include "intersect/method.h"
#include "reflect/secondary_rays.h"
#include "scene/scene.h"

namespace occam {

class EnvironmentMap;

// Reads what an outcome's texel holds (impostor texel, or envmap face texel).
struct TexelSource {
  std::function<glm::vec3(uint32_t)> colour;
  std::function<glm::vec3(uint32_t)> normal;
  std::function<uint32_t(uint32_t)> object;  // object index + 1
};
TexelSource texel_source(const ImpostorImage& image);
TexelSource texel_source(
    const EnvironmentMap& map);  // texel ids as EnvironmentMap::lookup writes them

struct ReferenceView {
  const SecondaryRays& rays;
  const std::vector<Hit>& truth;  // Embree, per ray, against the impostored objects only
  const Scene& scene;
  // Silhouette band, visibility and pixel error are judged in a pinhole image from the impostor's
  // centre: the impostor itself for a pinhole, the reference pinhole for a SPOC.
  const Camera<float>& impostor_camera;
  const ImpostorImage& impostor;
  double bounding_radius;
  int band_px = 2;  // the silhouette band's half width
};

struct MethodMetrics {
  std::string method;
  size_t rays = 0, truth_hits = 0, hits = 0;
  size_t band_truth_hits = 0, hidden_truth_hits = 0;
  size_t both_hit = 0;  // rays the truth and the method both hit: coverage's numerator
  double coverage = 0, band_coverage = 0, hidden_coverage = 0;
  double false_hit_rate = 0, wrong_surface_rate = 0;
  double t_error_mean = 0, position_error_mean = 0, position_error_p95 = 0;  // in bounding radii
  double angle_error_deg_mean = 0, normal_error_deg_mean = 0;
  double pixel_error_mean = 0, pixel_error_p95 = 0;  // reprojected into the impostor camera
  double image_rmse = 0, image_psnr_db = 0;
  double steps_mean = 0, steps_p95 = 0, steps_max = 0;
  std::array<size_t, kEndReasonCount> end_reasons{};
  double time_ms = 0, ns_per_ray = 0;  // intersection only
  std::string timer;                   // "gpu timestamps" or "cpu steady clock"
  std::vector<glm::vec3> image;        // the reflection image (eye resolution), black where missed
  std::vector<float> position_error;   // per eye pixel, bounding radii; 0 where not both hit
};

MethodMetrics evaluate(const ReferenceView& ref, const std::string& method,
                       std::span<const RayOutcome> outcomes, const TexelSource& texels);

// The ground-truth reflection image at eye resolution.
std::vector<glm::vec3> truth_image(const ReferenceView& ref);

}  // namespace occam
