#include "refract/solid_refraction.h"

#include <cmath>

#include <fmt/format.h>

#include "util/error.h"
#include "util/name_table.h"

namespace occam {
namespace {

// How far past a surface a new segment starts, relative to the scene's scale: Embree works in
// float, so a smaller gap lets a segment meet the surface it starts on.
// Below this cosine to the surface a ray grazes it: its segment inside may end within the gap,
// and a mesh's facet normal there says little about the surface.
constexpr double kGrazing = 1e-3;

double surface_gap(const glm::dvec3& p) {
  return 1e-5 * std::max(1.0, glm::length(p));
}

glm::dvec3 facing(const glm::dvec3& n, const glm::dvec3& d) {
  return glm::dot(n, d) < 0.0 ? n : -n;
}

}  // namespace

std::optional<glm::dvec3> refract_direction(const glm::dvec3& d, const glm::dvec3& n, double eta) {
  const double cos_i = -glm::dot(n, d);
  const double k = 1.0 - eta * eta * (1.0 - cos_i * cos_i);
  if (k < 0.0) return std::nullopt;
  return glm::normalize(eta * d + (eta * cos_i - std::sqrt(k)) * n);
}

namespace {

constexpr NameTable<PathEnd, 5> kPathEndNames = {{{PathEnd::kHitObject, "hit_object"},
                                                  {PathEnd::kEscaped, "escaped"},
                                                  {PathEnd::kBounceLimit, "bounce_limit"},
                                                  {PathEnd::kEntryLimit, "entry_limit"},
                                                  {PathEnd::kLost, "lost"}}};
static_assert(size_t(PathEnd::kLost) + 1 == kPathEndNames.size(), "a path end without a name");

}  // namespace

std::string_view path_end_name(PathEnd end) {
  return name_in(kPathEndNames, end);
}

namespace {

void check_eye_ray_and_index(const Ray& eye_ray, const SolidRefractionParams& params) {
  const glm::dvec3 o0 = eye_ray.origin, d0 = eye_ray.direction;
  if (!std::isfinite(o0.x + o0.y + o0.z + d0.x + d0.y + d0.z) || glm::length(d0) == 0.0)
    throw Error("trace_solid_refraction: the eye ray is not finite or has no direction");
  if (!(params.index >= 1e-3) || !std::isfinite(params.index))
    throw Error(fmt::format("trace_solid_refraction: index of refraction {} (expected >= 1e-3)",
                            params.index));
}

// Outside: the nearer of the glass and the object. The glass hit the path enters at, or none
// where the path ends outside (`path.end` says how).
std::optional<GlassHit> next_entry(const GlassSurface& glass, const ObjectTrace& object,
                                   const Ray& outside, const SolidRefractionParams& params,
                                   RefractedPath& path) {
  const std::optional<GlassHit> g = glass.hit(outside);
  const Hit h =
      object
          ? object(Ray{outside.origin, outside.direction, outside.t_min, g ? g->t : outside.t_max})
          : Hit{};
  if (h.hit() && (!g || h.t <= g->t)) {
    path.end = PathEnd::kHitObject;
    path.object_hit = h;
    return std::nullopt;
  }
  if (!g) {
    path.end = PathEnd::kEscaped;
    return std::nullopt;
  }
  if (path.entries == params.max_entries) {
    path.end = PathEnd::kEntryLimit;
    return std::nullopt;
  }
  return g;
}

// Where a path inside the glass ends: at `path`'s exit point along `d`, stopped there.
void end_inside(RefractedPath& path, PathEnd end, const glm::dvec3& o, const glm::dvec3& d) {
  path.end = end;
  path.exit_point = o;
  path.exit_direction = d;
}

// Inside, from the entry at `o` (the ray came along `before`, refracted to `d`): every crossing
// leaves the glass, unless it reflects totally. True when the path leaves, with `o`, `d` and
// `n_exit` where and how; false when it ends inside (`path.end` says how).
bool cross_glass(const GlassSurface& glass, const SolidRefractionParams& params,
                 const glm::dvec3& before, bool grazing, glm::dvec3 outward, glm::dvec3& o,
                 glm::dvec3& d, glm::dvec3& n_exit, RefractedPath& path) {
  bool first_segment = true;
  while (true) {
    const std::optional<GlassHit> exit = glass.hit(Ray{o, d, surface_gap(o)});
    if (!exit) {
      // A ray that only touched the glass (a grazing entry, or a segment along the surface)
      // goes on as if it had missed it; any other is a hole in the mesh.
      if (first_segment && (grazing || glm::dot(d, outward) > -kGrazing)) {
        d = before;
        n_exit = outward;
        return true;
      }
      end_inside(path, PathEnd::kLost, o, d);
      return false;
    }
    o = o + exit->t * d;
    const glm::dvec3 n = facing(exit->normal, d);
    if (const auto out = refract_direction(d, n, params.index)) {
      d = *out;
      n_exit = -n;
      return true;
    }
    d = glm::normalize(glm::reflect(d, n));
    outward = -n;
    first_segment = false;
    if (++path.bounces > params.max_bounces) {
      if (path.entries == 1) path.first_stay_bounces = path.bounces;
      path.tir = true;
      end_inside(path, PathEnd::kBounceLimit, o, d);
      return false;
    }
  }
}

}  // namespace

RefractedPath trace_solid_refraction(const GlassSurface& glass, const ObjectTrace& object,
                                     const Ray& eye_ray, const SolidRefractionParams& params) {
  check_eye_ray_and_index(eye_ray, params);
  RefractedPath path;
  glm::dvec3 o = eye_ray.origin, d = glm::normalize(eye_ray.direction);
  double t_min = eye_ray.t_min;
  path.exit_point = o;
  path.exit_direction = d;
  while (true) {
    const std::optional<GlassHit> g = next_entry(glass, object, Ray{o, d, t_min}, params, path);
    if (!g) return path;
    // Enter: from index 1 into the glass (never total reflection).
    o = o + g->t * d;
    if (path.entries++ == 0) path.entry_point = o;
    const glm::dvec3 outward = facing(g->normal, d);  // at the last point the path turned
    const glm::dvec3 before = d;
    const bool grazing = glm::dot(d, outward) > -kGrazing;
    d = *refract_direction(d, outward, 1.0 / params.index);
    glm::dvec3 n_exit(0.0);
    if (!cross_glass(glass, params, before, grazing, outward, o, d, n_exit, path)) return path;
    if (path.entries == 1) path.first_stay_bounces = path.bounces;
    path.exit_point = o;
    path.exit_direction = d;
    path.exit_normal = n_exit;
    t_min = surface_gap(o);
  }
}

}  // namespace occam
