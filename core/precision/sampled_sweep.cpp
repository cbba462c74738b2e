#include "precision/sampled_sweep.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>

#include <fmt/format.h>

#include "impostor/placement.h"
#include "precision/precision_report.h"
#include "precision/sample_points.h"
#include "precision/stiff_cases.h"

namespace occam {
namespace {

double log_uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::exp(std::log(lo) +
                  (std::log(hi) - std::log(lo)) * std::uniform_real_distribution<double>()(rng));
}

// One random placement of a camera: where it sits and what it was given, for the bands.
struct Placement {
  ParamSet params;
  glm::dvec3 eye{0.0};
  double distance = 0;  // bounding radii from the object's centre
  double fov = 0;       // degrees; 0 where the camera has no field of view
  double aspect = 1;    // width over height
  int height = 0;
};

// On a unit object at `center`, from a random side 1.06 to 30 radii away, with the camera's
// parameter set on top and then whatever of these the camera has: a field of view of 1 to 170
// degrees, a principal point off the image's centre, a view height, a pole off the object's
// centre. Images 64 to 1024 px high, aspect 1/8 to 8.
Placement random_placement(const CameraEntry& entry, const ParamSet& set, const glm::dvec3& center,
                           std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u;
  const ParamTable& table = entry.parameters();
  Placement p;
  p.distance = log_uniform(rng, 1.06, 30.0);
  const int heights[] = {64, 256, 1024};
  p.height = heights[rng() % 3];
  p.aspect = log_uniform(rng, 1.0 / 8, 8.0);
  const int width = std::clamp(int(std::lround(p.height * p.aspect)), 8, 4096);
  p.aspect = double(width) / p.height;
  const glm::dvec3 from = random_unit_vector(rng);
  p.params = place_camera(entry, {center, 1.0}, from, p.height, p.distance);
  p.eye = center + from * p.distance;
  for (const auto& [key, v] : set.values()) p.params.set(key, v.value, v.where);
  const auto put = [&](const char* key, ParamValue v) {
    if (table.find(key)) p.params.set(key, std::move(v));
  };
  put("width", int64_t(width));
  if (table.find("fov_y_deg")) {
    p.fov = log_uniform(rng, 1.0, 170.0);
    p.params.set("fov_y_deg", p.fov);
  }
  put("cx", width * (0.5 + 0.5 * (u(rng) - 0.5)));
  put("cy", p.height * (0.5 + 0.5 * (u(rng) - 0.5)));
  put("view_height", 2.1 * log_uniform(rng, 0.25, 4.0));
  put("pole", center + 0.5 * std::cbrt(u(rng)) * random_unit_vector(rng));
  return p;
}

std::string band_of(double v, const std::vector<double>& edges, const char* format) {
  for (size_t i = 0; i + 1 < edges.size(); ++i)
    if (v < edges[i + 1] || i + 2 == edges.size())
      return fmt::format(fmt::runtime(format), edges[i], edges[i + 1]);
  return "";
}

Quantiles quantiles(std::vector<double>& v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const auto at = [&](size_t percent) {
    return v[std::min(v.size() - 1, v.size() * percent / 100)];
  };
  return {at(50), at(99), v.back()};
}

struct Pool {
  SweepBand band;
  std::vector<double> pixel, depth, position;
};

class Sweep {
 public:
  explicit Sweep(size_t points) : points_(points) {}

  // Measures `samples` on the placed camera and pools them into each of `bands` (region, band).
  void add(const std::string& camera, const std::string& set,
           const std::vector<std::pair<std::string, std::string>>& bands,
           const Camera<double>& cam_d, const Camera<float>& cam_f,
           const std::vector<PrecisionSample>& samples, const glm::dvec3& eye,
           double offset_px = 0) {
    if (samples.empty()) return;
    std::vector<PointError> errors;
    const FloatPrecision r = measure_float_precision(cam_d, cam_f, samples, eye, &errors);
    if (r.measured == 0) return;
    const bool over_pixel = r.pixel_p99 > Float32Budget::pixel(cam_d.width());
    const bool over_depth = r.depth.value > Float32Budget::kRelative;
    const bool over_position = r.position.value > Float32Budget::kRelative;
    const bool over = r.non_finite > 0 || over_pixel || over_depth || over_position;
    bool unresolved = false;
    if (over && r.non_finite == 0) {
      std::vector<double> px, rel;
      const double eye_size = std::max({std::abs(eye.x), std::abs(eye.y), std::abs(eye.z)});
      for (const PrecisionSample& s : samples) {
        px.push_back(float_resolution_px(cam_d, s.world, eye));
        const glm::dvec3 a = glm::abs(s.world);
        rel.push_back(0x1p-24 * (std::max({a.x, a.y, a.z}) + eye_size) /
                      std::max(glm::length(s.world - eye), 1e-300));
      }
      const double px99 = quantiles(px).p99, rel99 = quantiles(rel).p99;
      unresolved = (!over_pixel || px99 > 0.25 * Float32Budget::pixel(cam_d.width())) &&
                   (!(over_depth || over_position) || rel99 > 0.25 * Float32Budget::kRelative);
      unresolved |= offset_px > 0 && offset_px < 10 * px99;
    }
    for (const auto& [region, band] : bands) {
      Pool& pool = at(camera, set, region, band);
      ++pool.band.placements;
      pool.band.over += over ? 1 : 0;
      pool.band.over_unresolved += unresolved ? 1 : 0;
      pool.band.over_pixel |= over_pixel;
      pool.band.over_depth |= over_depth;
      pool.band.over_position |= over_position;
      pool.band.points += r.measured;
      pool.band.domain_disagreements += r.domain_disagreements;
      pool.band.non_finite += r.non_finite;
      for (const PointError& e : errors) {
        pool.pixel.push_back(e.pixel);
        pool.depth.push_back(e.depth);
        if (e.position >= 0) pool.position.push_back(e.position);
      }
    }
  }
  void refused(const std::string& camera, const std::string& set, const std::string& region,
               const std::string& band) {
    ++at(camera, set, region, band).band.refused;
  }
  size_t points() const { return points_; }

  std::vector<SweepBand> bands() {
    std::vector<SweepBand> out;
    for (Pool& p : pools_) {
      p.band.pixel = quantiles(p.pixel);
      p.band.depth = quantiles(p.depth);
      p.band.position = quantiles(p.position);
      out.push_back(p.band);
    }
    return out;
  }

 private:
  Pool& at(const std::string& camera, const std::string& set, const std::string& region,
           const std::string& band) {
    const std::string key = camera + "\n" + set + "\n" + region + "\n" + band;
    const auto [it, added] = index_.emplace(key, pools_.size());
    if (added) pools_.push_back({{camera, set, region, band}, {}, {}, {}});
    return pools_[it->second];
  }
  size_t points_;
  std::map<std::string, size_t> index_;
  std::vector<Pool> pools_;  // in the order first met
};

struct Built {
  std::unique_ptr<Camera<double>> d;
  std::unique_ptr<Camera<float>> f;
};

std::optional<Built> build(const CameraEntry& entry, const ParamSet& params) {
  try {
    return Built{make_camera<double>(entry, params), make_camera<float>(entry, params)};
  } catch (const Error&) {
    return std::nullopt;
  }
}

// The view's bands: the placement's field of view, aspect, distance and image height.
std::vector<std::pair<std::string, std::string>> view_bands(const Placement& p) {
  std::vector<std::pair<std::string, std::string>> bands;
  if (p.fov > 0)
    bands.push_back(
        {"view: field of view (deg)", band_of(p.fov, {1, 10, 60, 120, 170}, "{:g}-{:g}")});
  bands.push_back({"view: aspect (w/h)", band_of(p.aspect, {0.125, 0.5, 2, 8}, "{:g}-{:g}")});
  bands.push_back({"view: distance (radii)", band_of(p.distance, {1.06, 1.5, 4, 30}, "{:g}-{:g}")});
  bands.push_back({"view: height (px)", fmt::format("{}", p.height)});
  return bands;
}

void sweep_placement(Sweep& sweep, const CameraEntry& entry, const NamedParams& set,
                     std::mt19937_64& rng) {
  const std::string camera(entry.name);
  const size_t n = sweep.points();
  const Placement p = random_placement(entry, set.params, glm::dvec3(0.0), rng);
  const auto built = build(entry, p.params);
  if (!built) {
    for (const auto& [region, band] : view_bands(p)) sweep.refused(camera, set.name, region, band);
    return;
  }
  const Camera<double>& cam = *built->d;
  sweep.add(camera, set.name, view_bands(p), cam, *built->f, depth_points(cam, n, rng), p.eye);

  // Near the eye: the same camera with near at 1e-4 of its distance, points at 1e-3 to 1e-1 of it.
  ParamSet near = p.params;
  near.set("near", 1e-4 * p.distance);
  if (const auto close = build(entry, near))
    for (double f : {1e-3, 1e-2, 1e-1})
      sweep.add(camera, set.name, {{kNearEye, fmt::format("{:g}", f)}}, *close->d, *close->f,
                depth_points(*close->d, n, rng, f * p.distance, 2 * f * p.distance), p.eye);

  if (const auto* with_pole = dynamic_cast<const HasImagePole<double>*>(&cam)) {
    for (double r : {1.0, 1e-1, 1e-2, 1e-3})
      sweep.add(camera, set.name, {{kPole, fmt::format("{:g}", r)}}, cam, *built->f,
                pole_points(*with_pole, r, n, rng), p.eye);
    for (double k : {10.0, 1.0, 0.1})
      sweep.add(camera, set.name, {{kPoleThresholds, fmt::format("{:g}", k)}}, cam, *built->f,
                pole_points(*with_pole, k, n, rng, true), p.eye);
  }

  const std::vector<Seam> seams = find_seams(cam, n / 2, rng);
  for (double px : {1e-3, 1e-4, 1e-5, 1e-6, 1e-7})
    sweep.add(camera, set.name, {{kSeam, fmt::format("{:g}", px)}}, cam, *built->f,
              seam_points(cam, seams, px, rng), p.eye, px);
  for (double k : {100.0, 10.0, 1.0, 0.1})
    sweep.add(camera, set.name, {{kSeamResolutions, fmt::format("{:g}", k)}}, cam, *built->f,
              seam_points(cam, seams, k, rng, true, p.eye), p.eye);

  if (cam.caps().piecewise_linear_rays)
    for (double offset : {1e-4, 1e-6})
      sweep.add(camera, set.name, {{kPlane, fmt::format("{:g}", offset)}}, cam, *built->f,
                plane_points(cam, offset, n, rng), p.eye);
}

// The object left off the origin, 1e2 to 1e5 out: what rebasing (scene/mesh_import.cpp) is worth
// over the sampled placements, and whether the camera builds there.
void sweep_offset(Sweep& sweep, const CameraEntry& entry, const NamedParams& set, double offset,
                  std::mt19937_64& rng) {
  const std::string camera(entry.name), band = fmt::format("{:g}", offset);
  const glm::dvec3 center = offset * random_unit_vector(rng);
  const Placement p = random_placement(entry, set.params, center, rng);
  const auto built = build(entry, p.params);
  if (!built) return sweep.refused(camera, set.name, kOffset, band);
  sweep.add(camera, set.name, {{kOffset, band}}, *built->d, *built->f,
            depth_points(*built->d, sweep.points(), rng), p.eye);
}

}  // namespace

std::vector<SweepBand> measure_sampled_sweep(const SweepOptions& options) {
  Sweep sweep(options.points);
  for (const CameraEntry& entry : camera_registry())
    for (const NamedParams& set : precision_parameter_sets(entry)) {
      std::mt19937_64 rng(options.seed);
      for (size_t i = 0; i < options.parameter_sets; ++i) sweep_placement(sweep, entry, set, rng);
      for (double offset : {1e2, 1e4, 1e5})
        for (size_t i = 0; i < std::max<size_t>(1, options.parameter_sets / 4); ++i)
          sweep_offset(sweep, entry, set, offset, rng);
    }
  return sweep.bands();
}

}  // namespace occam
