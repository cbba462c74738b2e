#include "precision/stiff_cases.h"

#include <cmath>
#include <functional>
#include <random>

#include <fmt/format.h>

#include "cameras/image_pole.h"
#include "impostor/placement.h"
#include "precision/sample_points.h"

namespace occam {
namespace {

constexpr int kResolution = 256;

struct Placed {
  ParamSet params;
  std::unique_ptr<Camera<double>> camera;  // null when the camera refused the placement
  glm::dvec3 position;
  std::string error = {};
};

// The camera placed on an object of radius `scale` at `center`, with the overrides on top.
Placed place(const CameraEntry& entry, const ParamSet& overrides, const glm::dvec3& center,
             double scale, int resolution, double near_depth = 0, double far_depth = 0) {
  const BoundingSphere sphere{center, scale};
  Placed p{precision_placement(entry, sphere, resolution, overrides), nullptr,
           precision_camera_position(sphere)};
  if (near_depth > 0) p.params.set("near", near_depth);
  if (far_depth > 0) p.params.set("far", far_depth);
  try {
    p.camera = make_camera<double>(entry, p.params);
  } catch (const Error& e) {
    p.error = e.what();
  }
  return p;
}

// The pixel ray's direction at `depth`, by a central difference in double.
std::optional<glm::dvec3> ray_direction(const Camera<double>& cam, const glm::dvec2& px,
                                        double depth) {
  const double h = 1e-4 * depth;
  const auto a = cam.unproject(px, depth - h), b = cam.unproject(px, depth + h);
  if (!a || !b || glm::length(*b - *a) == 0) return std::nullopt;
  return glm::normalize(*b - *a);
}

// Points inside the object with directions `angle` radians off the pixel's own ray: a world ray
// that grazes along the camera's line of sight barely moves in the image.
std::vector<PrecisionSample> grazing_points(const Camera<double>& cam, const glm::dvec3& center,
                                            double radius, double angle, size_t n,
                                            std::mt19937_64& rng) {
  std::vector<PrecisionSample> out;
  for (const PrecisionSample& s : ball_points(center, radius, n, rng)) {
    const auto p = cam.project(s.world);
    if (!p) continue;
    const auto along = ray_direction(cam, p->pixel, p->depth);
    if (!along) continue;
    const glm::dvec3 side = glm::normalize(glm::cross(*along, s.direction));
    out.push_back({s.world, std::cos(angle) * *along + std::sin(angle) * side, side});
  }
  return out;
}

}  // namespace

std::vector<NamedParams> precision_parameter_sets(const CameraEntry& camera) {
  std::vector<NamedParams> sets{{"defaults", ParamSet(SourceLocation{"precision table"})}};
  if (camera.contract_parameter_sets)
    for (NamedParams& s : camera.contract_parameter_sets()) sets.push_back(std::move(s));
  return sets;
}

ParamSet precision_placement(const CameraEntry& camera, const BoundingSphere& sphere,
                             int resolution, const ParamSet& overrides) {
  ParamSet params = place_camera(camera, sphere, kPrecisionFromDirection, resolution);
  for (const auto& [key, v] : overrides.values()) params.set(key, v.value, v.where);
  return params;
}

glm::dvec3 precision_camera_position(const BoundingSphere& sphere) {
  return sphere.center +
         kPrecisionFromDirection * (3.0 * sphere.radius);  // place_camera's distance
}

std::vector<StiffCase> stiff_cases(const CameraEntry& camera, const ParamSet& overrides,
                                   size_t samples, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<StiffCase> cases;
  using Sampler = std::function<std::vector<PrecisionSample>(const Camera<double>&)>;
  // A case whose camera refused its placement keeps the reason instead of points.
  auto add = [&](std::string axis, std::string value, Placed placed, const Sampler& sample) {
    std::vector<PrecisionSample> points;
    if (placed.camera) points = sample(*placed.camera);
    if (placed.camera && points.empty()) return;  // the axis does not apply (no planes)
    cases.push_back({std::move(axis), std::move(value), std::move(placed.params), placed.position,
                     std::move(points), std::move(placed.error)});
  };
  const glm::dvec3 origin(0.0);
  auto in_ball = [&](const glm::dvec3& center, double radius) -> Sampler {
    return [&rng, center, radius, samples](const Camera<double>&) {
      return ball_points(center, radius, samples, rng);
    };
  };

  // Near 1e-3 to 1e-1: between the rows that fail (1e-4) and pass (1), where placement puts near
  // (impostor/placement.cpp: 1e-2 bounding radii at the closest placement). Drawn from a
  // generator of their own, so the other rows keep their points.
  std::mt19937_64 between_rng(seed + 1);
  for (const auto& [near_depth, far_depth] :
       {std::pair{1e-4, 1e2}, std::pair{1e-3, 1e2}, std::pair{1e-2, 1e2}, std::pair{1e-1, 1e2},
        std::pair{1e-4, 1e6}, std::pair{1.0, 1e6}}) {
    const bool between = near_depth > 1e-4 && near_depth < 1.0;
    add("depth range", fmt::format("{:g} to {:g}", near_depth, far_depth),
        place(camera, overrides, origin, 1.0, kResolution, near_depth, far_depth),
        [&](const Camera<double>& c) {
          return depth_points(c, samples, between ? between_rng : rng);
        });
  }
  for (double scale : {1e-3, 1.0, 1e4})
    add("scale", fmt::format("{:g}", scale), place(camera, overrides, origin, scale, kResolution),
        in_ball(origin, scale));
  // Not rebased: the object left where it lies. occam's scenes rebase every object to its
  // bounding sphere's centre in double when they load it (scene/mesh_import.cpp), so in a run
  // the offset is always 0; these rows say what that rebasing is worth.
  for (double offset : {1e2, 1e4, 1e6}) {
    const glm::dvec3 center = glm::normalize(glm::dvec3(1, -2, 3)) * offset;
    add("offset, not rebased", fmt::format("{:g}", offset),
        place(camera, overrides, center, 1.0, kResolution), in_ball(center, 1.0));
  }
  for (double angle : {1e-2, 1e-4, 1e-6})
    add("grazing (rad)", fmt::format("{:g}", angle),
        place(camera, overrides, origin, 1.0, kResolution), [&](const Camera<double>& c) {
          return grazing_points(c, origin, 1.0, angle, samples, rng);
        });
  for (int resolution : {16, 4096})
    add("resolution", fmt::format("{}", resolution),
        place(camera, overrides, origin, 1.0, resolution), in_ball(origin, 1.0));
  for (double offset : {1e-3, 1e-6, 1e-9}) {
    Placed p = place(camera, overrides, origin, 1.0, kResolution);
    if (!p.camera) continue;
    if (p.camera->caps().piecewise_linear_rays)
      add("beside a plane (depth)", fmt::format("{:g}", offset), std::move(p),
          [&](const Camera<double>& c) { return plane_points(c, offset, samples, rng); });
    else if (const auto* with_pole = dynamic_cast<const HasImagePole<double>*>(p.camera.get()))
      add("beside the pole (px)", fmt::format("{:g}", offset), std::move(p),
          [&, with_pole](const Camera<double>&) {
            return pole_points(*with_pole, offset, samples, rng);
          });
  }
  return cases;
}

}  // namespace occam
