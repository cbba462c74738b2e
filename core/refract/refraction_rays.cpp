#include "refract/refraction_rays.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <tbb/parallel_for.h>

#include <fmt/format.h>

#include "scene/analytic_primitive.h"
#include "scene/procedural.h"
#include "util/name_table.h"

namespace occam {
namespace {

// The value at quantile q of `v` (sorted in place); 0 for none.
double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, size_t(q * double(v.size())))];
}

bool leaves(const RefractedPath& p) {
  return p.end == PathEnd::kHitObject || p.end == PathEnd::kEscaped;
}

// The exit point and direction errors of a set of pixels.
struct Errors {
  std::vector<double> point, dir;
};

constexpr size_t kBands = std::size(kImpactBandEdges) - 1;

// The band of kImpactBandEdges that holds `impact`; the last takes all above its lower edge.
size_t band_of(double impact) {
  size_t b = 0;
  while (b + 1 < kBands && impact >= kImpactBandEdges[b + 1]) ++b;
  return b;
}

}  // namespace

namespace {

constexpr NameTable<ExitMethod, 5> kExitMethodNames = {{{ExitMethod::kSingle, "single"},
                                                        {ExitMethod::kExact, "exact"},
                                                        {ExitMethod::kBackSearch, "back_search"},
                                                        {ExitMethod::kWyman05, "wyman05"},
                                                        {ExitMethod::kTirK, "tir_k"}}};
static_assert(kExitMethodNames.size() == std::size(kAllExitMethods), "an exit without a name");

}  // namespace

std::string_view exit_method_name(ExitMethod m) {
  return name_in(kExitMethodNames, m);
}

std::unique_ptr<GlassSurface> glass_of(const Reflector& r,
                                       const std::optional<AnalyticPrimitive>& smooth) {
  if (smooth && r.shape != ReflectorShape::kPlane) return analytic_glass({*smooth});
  if (r.shape == ReflectorShape::kSphere) {
    AnalyticPrimitive sphere;
    sphere.size = glm::dvec3(r.radius);
    sphere.to_world[3] = glm::dvec4(r.center, 1.0);
    return analytic_glass({sphere});
  }
  if (r.shape == ReflectorShape::kMesh) return mesh_glass(r.mesh);
  throw Error(
      "a plane reflector bounds no solid, so it cannot be glass; expected a sphere or "
      "torus reflector");
}

BoundingSphere glass_bounds(const Reflector& r) {
  if (r.shape == ReflectorShape::kMesh) return r.mesh.bounding_sphere();
  return {r.center, r.radius};
}

TriangleMesh glass_mesh(const Reflector& r, const std::optional<AnalyticPrimitive>& smooth) {
  if (smooth && smooth->kind == AnalyticPrimitive::Kind::kTorus &&
      r.shape != ReflectorShape::kPlane)
    return tessellate(*smooth, 96);
  if (r.shape == ReflectorShape::kMesh) return r.mesh;
  if (r.shape != ReflectorShape::kSphere) glass_of(r);  // the plane's error
  TriangleMesh sphere = make_sphere(r.radius, 192, 96);
  sphere.transform(make_transform(r.center, {1, 0, 0}, 0.0, 1.0));
  return sphere;
}

double impact_parameter(const Ray& eye_ray, const BoundingSphere& glass) {
  const glm::dvec3 d = glm::normalize(eye_ray.direction), to_centre = glass.center - eye_ray.origin;
  const double closest = glm::length(glm::cross(to_centre, d));  // cancellation-free
  return glass.radius > 0 ? closest / glass.radius : 0.0;
}

RefractionPaths trace_refraction_paths(const GlassSurface& glass, const BoundingSphere& bounds,
                                       const Eye& eye, int resolution,
                                       const SolidRefractionParams& params,
                                       const ObjectTrace& object) {
  const auto camera = eye_camera(eye, resolution);
  std::vector<RefractedPath> all(size_t(resolution) * size_t(resolution));
  tbb::parallel_for(size_t(0), all.size(), [&](size_t i) {
    all[i] = trace_solid_refraction(glass, object, eye_pixel_ray(*camera, uint32_t(i)), params);
  });
  RefractionPaths out;
  out.width = out.height = resolution;
  out.max_bounces = params.max_bounces;
  out.truth = glass.truth_name();
  for (size_t i = 0; i < all.size(); ++i) {
    if (all[i].entries == 0) continue;  // the eye sees past the glass here
    out.pixel.push_back(uint32_t(i));
    out.paths.push_back(all[i]);
    out.impact.push_back(impact_parameter(eye_pixel_ray(*camera, uint32_t(i)), bounds));
  }
  return out;
}

RefractionPaths trace_refraction_paths(const Reflector& reflector, const Eye& eye, int resolution,
                                       const SolidRefractionParams& params,
                                       const ObjectTrace& object) {
  return trace_refraction_paths(*glass_of(reflector), glass_bounds(reflector), eye, resolution,
                                params, object);
}

ExitRays exact_exit_rays(const RefractionPaths& exact) {
  ExitRays out;
  out.rays.width = exact.width;
  out.rays.height = exact.height;
  out.bounces_followed = exact.max_bounces;
  for (size_t k = 0; k < exact.paths.size(); ++k) {
    const RefractedPath& p = exact.paths[k];
    if (p.tir) out.tir_pixels.push_back(exact.pixel[k]);
    if (!leaves(p)) continue;
    append_exit_ray(out, exact.pixel[k], p.exit_point, p.exit_normal, p.exit_direction,
                    p.first_stay_bounces);
  }
  return out;
}

void append_exit_ray(ExitRays& exit, uint32_t pixel, const glm::dvec3& point,
                     const glm::dvec3& normal, const glm::dvec3& direction, int bounces) {
  // Start a hair along the ray: the ray stays on its line, off the surface it leaves.
  const double gap = 1e-5 * std::max(1.0, glm::length(point));
  SecondaryRays& rays = exit.rays;
  rays.rays.push_back({point + gap * direction, direction});
  rays.pixel.push_back(pixel);
  rays.surface_point.emplace_back(point);
  rays.surface_normal.emplace_back(normal);
  exit.bounces.push_back(uint16_t(std::clamp(bounces, 0, 65535)));
}

namespace {

void check_exit_inputs(const ExitRays& method, const std::vector<Hit>& method_hits,
                       const RefractionPaths& exact) {
  const SecondaryRays& rays = method.rays;
  if (method_hits.size() != rays.rays.size() || method.bounces.size() != rays.rays.size())
    throw Error(fmt::format("compare_exits: {} hits and {} bounce counts for {} rays",
                            method_hits.size(), method.bounces.size(), rays.rays.size()));
  if (exact.impact.size() != exact.paths.size())
    throw Error(fmt::format("compare_exits: {} impact parameters for {} exact paths",
                            exact.impact.size(), exact.paths.size()));
}

// Per eye pixel, the method's ray there (-1: none) and whether it ended the path by TIR.
struct MethodPixels {
  std::vector<int64_t> ray_of;
  std::vector<uint8_t> tir;
};

MethodPixels method_pixels(const ExitRays& method, size_t pixels) {
  MethodPixels m{std::vector<int64_t>(pixels, -1), std::vector<uint8_t>(pixels, 0)};
  for (size_t i = 0; i < method.rays.pixel.size(); ++i)
    m.ray_of.at(method.rays.pixel[i]) = int64_t(i);
  for (uint32_t px : method.tir_pixels) m.tir.at(px) = 1;
  return m;
}

// The errors over the glass pixels compared, all and by band, kept for their quantiles.
struct ExitErrors {
  Errors all;
  std::vector<Errors> bands = std::vector<Errors>(kBands);
  std::vector<double> final_hit;
};

// TIR and internal reflections: the exact path `p` against the method at its pixel (ray `i`, or
// none; `tir` when the method ended it so).
void tally_tir_and_bounces(const ExitRays& method, const RefractedPath& p, int64_t i, bool tir,
                           ExitAgreement& a, ImpactBand& band) {
  ++band.glass_pixels;
  a.tir_truth += p.tir;
  band.tir_truth += p.tir;
  a.tir_method += tir;
  band.tir_method += tir;
  a.tir_agree += tir == p.tir;
  band.tir_agree += tir == p.tir;
  a.no_ray += i < 0 && !tir;
  // Paths that stay in the glass once, as the image-space methods model every path.
  const bool left = p.entries == 1 && leaves(p);
  const bool limit = p.entries == 1 && p.end == PathEnd::kBounceLimit;
  if (!left && !limit) return;
  ++a.bounce_compared;
  if (i >= 0)
    a.bounce_agree += left && method.bounces.at(size_t(i)) == p.first_stay_bounces;
  else if (tir)
    a.bounce_agree += limit && method.bounces_followed + 1 == p.first_stay_bounces;
}

// The method's ray `i` against the exact path `p`: whether both hit, and where the path left the
// glass, how far the ray's exit and final hit lie from the exact ones.
void compare_exit_ray(const ExitRays& method, const std::vector<Hit>& method_hits,
                      const RefractedPath& p, size_t i, size_t band_index, ExitAgreement& a,
                      ExitErrors& errors) {
  const SecondaryRays& rays = method.rays;
  const Ray& r = rays.rays[i];
  const Hit& h = method_hits[i];
  const bool exact_hit = p.end == PathEnd::kHitObject;
  if (h.hit() != exact_hit)
    ++a.hit_disagree;
  else
    ++a.hit_agree;
  if (!leaves(p)) return;
  ++a.compared;
  ++a.bands[band_index].compared;
  const double point = glm::distance(glm::dvec3(rays.surface_point[i]), p.exit_point);
  const glm::dvec3 u = glm::normalize(r.direction);  // the angle, well conditioned near 0
  const double dir =
      std::atan2(glm::length(glm::cross(u, p.exit_direction)), glm::dot(u, p.exit_direction));
  for (Errors* e : {&errors.all, &errors.bands[band_index]}) {
    e->point.push_back(point);
    e->dir.push_back(dir);
  }
  if (h.hit() && exact_hit)
    errors.final_hit.push_back(glm::distance(r.origin + h.t * r.direction,
                                             p.exit_point + p.object_hit.t * p.exit_direction));
}

void set_quantiles(ExitErrors& errors, ExitAgreement& a) {
  a.exit_point_p50 = quantile(errors.all.point, 0.5);
  a.exit_point_p99 = quantile(errors.all.point, 0.99);
  a.exit_dir_p50 = quantile(errors.all.dir, 0.5);
  a.exit_dir_p99 = quantile(errors.all.dir, 0.99);
  for (size_t b = 0; b < kBands; ++b) {
    ImpactBand& band = a.bands[b];
    band.exit_point_p50 = quantile(errors.bands[b].point, 0.5);
    band.exit_point_p99 = quantile(errors.bands[b].point, 0.99);
    band.exit_dir_p50 = quantile(errors.bands[b].dir, 0.5);
    band.exit_dir_p99 = quantile(errors.bands[b].dir, 0.99);
  }
  a.final_hit_p50 = quantile(errors.final_hit, 0.5);
  a.final_hit_p99 = quantile(errors.final_hit, 0.99);
}

}  // namespace

ExitAgreement compare_exits(const ExitRays& method, const std::vector<Hit>& method_hits,
                            const RefractionPaths& exact) {
  check_exit_inputs(method, method_hits, exact);
  ExitAgreement a;
  a.truth = exact.truth;
  a.glass_pixels = exact.paths.size();
  a.method_rays = method.rays.rays.size();
  const MethodPixels pixels = method_pixels(method, size_t(exact.width) * size_t(exact.height));
  for (size_t b = 0; b < kBands; ++b)
    a.bands.push_back({.lo = kImpactBandEdges[b], .hi = kImpactBandEdges[b + 1]});
  ExitErrors errors;
  for (size_t k = 0; k < exact.paths.size(); ++k) {
    const RefractedPath& p = exact.paths[k];
    const int64_t i = pixels.ray_of[exact.pixel[k]];
    a.impact_max = std::max(a.impact_max, exact.impact[k]);
    const size_t b = band_of(exact.impact[k]);
    tally_tir_and_bounces(method, p, i, pixels.tir[exact.pixel[k]], a, a.bands[b]);
    if (i >= 0) compare_exit_ray(method, method_hits, p, size_t(i), b, a, errors);
  }
  set_quantiles(errors, a);
  return a;
}

}  // namespace occam
