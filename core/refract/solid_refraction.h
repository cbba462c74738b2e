#pragma once
// The exact path of an eye ray through solid glass: it refracts in (Snell, relative index
// 1 / index), travels inside, refracts out or reflects totally (up to a bounce limit), and
// outside meets the object, the glass again, or nothing. The ground truth the exit-point
// methods are measured against.
#include <functional>
#include <optional>
#include <string_view>

#include "math/ray.h"
#include "refract/glass_surface.h"

namespace occam {

struct SolidRefractionParams {
  double index = 1.5;    // the glass's index of refraction; the outside has index 1
  int max_bounces = 4;   // total internal reflections a path may take; one more ends it
  int max_entries = 16;  // times a path may enter the glass (a concave solid re-enters)
};

// Why a path ended; every path ends with exactly one of these.
enum class PathEnd {
  kHitObject,    // left the glass and met the object
  kEscaped,      // left the glass (or never met it) and met nothing
  kBounceLimit,  // total internal reflection went on past max_bounces
  kEntryLimit,   // entered the glass more than max_entries times
  kLost,         // inside the glass, the ray met no surface: the mesh is not closed
};
std::string_view path_end_name(PathEnd end);

struct RefractedPath {
  PathEnd end = PathEnd::kEscaped;
  int entries = 0;   // 0: the ray never met the glass
  int bounces = 0;   // total internal reflections
  bool tir = false;  // total internal reflection ended the path (end == kBounceLimit)
  // Internal reflections before the path first left the glass; while it has entered once
  // (entries == 1), its end says how that stay ended.
  int first_stay_bounces = 0;
  glm::dvec3 entry_point{0.0};  // the first entry
  // The last ray to leave the glass (its point on the surface, unit direction); for a path the
  // bounce limit ended, the last reflection point and the reflected direction.
  glm::dvec3 exit_point{0.0}, exit_direction{0.0};
  glm::dvec3 exit_normal{0.0};  // the glass's outward unit normal at exit_point
  Hit object_hit;  // along the last segment, when end == kHitObject (t from exit_point)
};

// Snell's law for unit `d` meeting a surface whose unit normal `n` faces against it, with
// eta = n_from / n_to: the unit refracted direction, or none under total internal reflection.
// At the critical angle the ray leaves along the surface.
std::optional<glm::dvec3> refract_direction(const glm::dvec3& d, const glm::dvec3& n, double eta);

// The object the path can meet outside the glass: the nearest hit with t in (t_min, t_max), or
// a Hit with hit() false.
using ObjectTrace = std::function<Hit(const Ray&)>;

// The path of `eye_ray` (unit direction). `object` may be empty: paths then end kEscaped once
// they leave the glass. Throws an Error for a non-finite ray or index < 1e-3.
RefractedPath trace_solid_refraction(const GlassSurface& glass, const ObjectTrace& object,
                                     const Ray& eye_ray, const SolidRefractionParams& params);

}  // namespace occam
