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

RefractedPath trace_solid_refraction(const GlassSurface& glass, const ObjectTrace& object,
                                     const Ray& eye_ray, const SolidRefractionParams& params) {
  const glm::dvec3 o0 = eye_ray.origin, d0 = eye_ray.direction;
  if (!std::isfinite(o0.x + o0.y + o0.z + d0.x + d0.y + d0.z) || glm::length(d0) == 0.0)
    throw Error("trace_solid_refraction: the eye ray is not finite or has no direction");
  if (!(params.index >= 1e-3) || !std::isfinite(params.index))
    throw Error(fmt::format("trace_solid_refraction: index of refraction {} (expected >= 1e-3)",
                            params.index));
  RefractedPath path;
  glm::dvec3 o = o0, d = glm::normalize(d0);
  double t_min = eye_ray.t_min;
  path.exit_point = o;
  path.exit_direction = d;
  while (true) {
    // Outside: the nearer of the glass and the object.
    const Ray outside{o, d, t_min};
    const std::optional<GlassHit> g = glass.hit(outside);
    const Hit h = object ? object(Ray{o, d, t_min, g ? g->t : outside.t_max}) : Hit{};
    if (h.hit() && (!g || h.t <= g->t)) {
      path.end = PathEnd::kHitObject;
      path.object_hit = h;
      return path;
    }
    if (!g) {
      path.end = PathEnd::kEscaped;
      return path;
    }
    if (path.entries == params.max_entries) {
      path.end = PathEnd::kEntryLimit;
      return path;
    }
    // Enter: from index 1 into the glass (never total reflection).
    o = o + g->t * d;
    if (path.entries++ == 0) path.entry_point = o;
    glm::dvec3 outward = facing(g->normal, d);  // at the last point the path turned
    const glm::dvec3 before = d;
    const bool grazing = glm::dot(d, outward) > -kGrazing;
    d = *refract_direction(d, outward, 1.0 / params.index);
    // Inside: every crossing leaves the glass, unless it reflects totally.
    bool first_segment = true;
    glm::dvec3 n_exit(0.0);
    while (true) {
      const std::optional<GlassHit> exit = glass.hit(Ray{o, d, surface_gap(o)});
      if (!exit) {
        // A ray that only touched the glass (a grazing entry, or a segment along the surface)
        // goes on as if it had missed it; any other is a hole in the mesh.
        if (first_segment && (grazing || glm::dot(d, outward) > -kGrazing)) {
          d = before;
          n_exit = outward;
          break;
        }
        path.end = PathEnd::kLost;
        path.exit_point = o;
        path.exit_direction = d;
        return path;
      }
      o = o + exit->t * d;
      const glm::dvec3 n = facing(exit->normal, d);
      if (const auto out = refract_direction(d, n, params.index)) {
        d = *out;
        n_exit = -n;
        break;
      }
      d = glm::normalize(glm::reflect(d, n));
      outward = -n;
      first_segment = false;
      if (++path.bounces > params.max_bounces) {
        if (path.entries == 1) path.first_stay_bounces = path.bounces;
        path.end = PathEnd::kBounceLimit;
        path.tir = true;
        path.exit_point = o;
        path.exit_direction = d;
        return path;
      }
    }
    if (path.entries == 1) path.first_stay_bounces = path.bounces;
    path.exit_point = o;
    path.exit_direction = d;
    path.exit_normal = n_exit;
    t_min = surface_gap(o);
  }
}

}  // namespace occam
