#pragma once
// Solid glass in the scene: the reflector's shape made of glass, the eye's exact paths through
// it, and the rays each exit-point method sends on to the impostor. The rays are plain
// SecondaryRays, so the intersection methods answer them as they answer reflected rays.
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "reflect/secondary_rays.h"
#include "refract/solid_refraction.h"
#include "scene/analytic_primitive.h"
#include "util/error.h"

namespace occam {

// How a method finds where the refracted ray leaves the glass.
enum class ExitMethod {
  kSingle,      // no exit surface: bent once at the entry, as if the glass were infinitely thick
  kExact,       // the exact path through the glass (refract/solid_refraction.h)
  kBackSearch,  // the refracted ray searched against the back-face map (refract/back_search_exit.h)
  kWyman05,     // Wyman 2005's distance blend on the back-face map (refract/wyman05_exit.h)
  kTirK,        // front and back maps, up to scene.max_bounces internal reflections
                // (Davis & Wyman 2007; refract/tir_k_exit.h)
};
inline constexpr ExitMethod kAllExitMethods[] = {ExitMethod::kSingle, ExitMethod::kExact,
                                                 ExitMethod::kBackSearch, ExitMethod::kWyman05,
                                                 ExitMethod::kTirK};
std::string_view exit_method_name(ExitMethod m);

// The reflector as a solid: a sphere in closed form, a mesh (the torus) through Embree, or the
// closed form `smooth` a mesh tessellates (reflect/reflector_setup.h's smooth_reflector) when
// given. A plane bounds no solid: an Error.
std::unique_ptr<GlassSurface> glass_of(const Reflector& reflector,
                                       const std::optional<AnalyticPrimitive>& smooth = {});
BoundingSphere glass_bounds(const Reflector& reflector);
// The solid as triangles, for raster capture: the reflector's mesh, or its sphere (or `smooth`,
// when given) tessellated finely (192 x 96; a torus 256 x 96).
TriangleMesh glass_mesh(const Reflector& reflector,
                        const std::optional<AnalyticPrimitive>& smooth = {});

// How near the glass's rim an eye ray passes: its closest approach to the centre of the glass's
// bounding sphere over that sphere's radius (a sphere's impact parameter; 1 grazes its rim).
double impact_parameter(const Ray& eye_ray, const BoundingSphere& glass);

// The exact path of the eye ray of every eye pixel that enters the glass.
struct RefractionPaths {
  int width = 0, height = 0;
  int max_bounces = 0;  // the limit the paths were traced with
  std::string truth;    // the surface traced (GlassSurface::truth_name)
  std::vector<uint32_t> pixel;
  std::vector<RefractedPath> paths;
  std::vector<double> impact;  // per path, its eye ray's impact_parameter
};
RefractionPaths trace_refraction_paths(const GlassSurface& glass, const BoundingSphere& bounds,
                                       const Eye& eye, int resolution,
                                       const SolidRefractionParams& params,
                                       const ObjectTrace& object);
// Through glass_of(reflector), within glass_bounds(reflector).
RefractionPaths trace_refraction_paths(const Reflector& reflector, const Eye& eye, int resolution,
                                       const SolidRefractionParams& params,
                                       const ObjectTrace& object);

// What an exit method sends on: a ray for each eye pixel whose path it lets out of the glass,
// and the pixels it ended by total internal reflection.
struct ExitRays {
  SecondaryRays rays;
  // Per ray: internal reflections before the path first left the glass (the image-space
  // methods' paths stay once).
  std::vector<uint16_t> bounces;
  std::vector<uint32_t> tir_pixels;
  // A TIR pixel reflected this many times and then once more, which ended it.
  int bounces_followed = 0;
};

// The exact exit: a ray from each path's last exit, for paths that leave the glass (those the
// bounce limit or the entry limit ended send none).
ExitRays exact_exit_rays(const RefractionPaths& exact);
// Appends the ray that leaves the glass at `point` (outward unit `normal`) along unit
// `direction`, for eye `pixel`, whose path took `bounces` internal reflections in its first stay.
void append_exit_ray(ExitRays& exit, uint32_t pixel, const glm::dvec3& point,
                     const glm::dvec3& normal, const glm::dvec3& direction, int bounces);

// The impact bands the agreement is split into: [0, 0.5), [0.5, 0.8), [0.8, 0.95), [0.95, 1]
// (the last takes the few above 1 a mesh's bounding sphere lets through).
inline constexpr double kImpactBandEdges[] = {0.0, 0.5, 0.8, 0.95, 1.0};

// The agreement over the glass pixels whose impact parameter lies in [lo, hi).
struct ImpactBand {
  double lo = 0, hi = 0;
  size_t glass_pixels = 0, compared = 0;
  size_t tir_truth = 0, tir_method = 0, tir_agree = 0;
  double exit_point_p50 = 0, exit_point_p99 = 0;
  double exit_dir_p50 = 0, exit_dir_p99 = 0;  // radians
};

// A method's rays against the exact paths, per eye pixel both have.
struct ExitAgreement {
  std::string truth;        // the exact paths' surface (RefractionPaths::truth)
  double impact_max = 0;    // the largest impact parameter of a glass pixel
  size_t glass_pixels = 0;  // pixels whose eye ray enters the glass
  size_t method_rays = 0;   // rays the method sent on
  size_t compared = 0;      // pixels with a method ray and an exact path that left the glass
  double exit_point_p50 = 0, exit_point_p99 = 0;  // |method's exit - exact exit|, world units
  double exit_dir_p50 = 0, exit_dir_p99 = 0;      // angle to the exact exit direction, radians
  size_t tir_truth = 0;                           // exact paths total internal reflection ended
  size_t tir_method = 0;  // glass pixels the method ended by total internal reflection
  size_t tir_agree = 0;   // glass pixels on which both agree whether TIR ended the path
  size_t no_ray = 0;      // glass pixels the method neither sent on nor ended by TIR
  // Internal reflections, on the paths that stay in the glass once (what the image-space
  // methods model): pixels whose exact path left the glass or met the bounce limit without
  // entering it again, and those on which the method took as many reflections and ended the
  // same way.
  size_t bounce_compared = 0, bounce_agree = 0;
  // The final hit, the method's ray traced against the object beside the exact path's hit.
  size_t hit_agree = 0;                         // both miss, or both hit (distances below)
  size_t hit_disagree = 0;                      // one hits, the other not
  double final_hit_p50 = 0, final_hit_p99 = 0;  // distance between both hits, world units
  std::vector<ImpactBand> bands;                // by kImpactBandEdges, every band listed
};
// `method_hits[i]` answers `method.rays.rays[i]` against the real object.
ExitAgreement compare_exits(const ExitRays& method, const std::vector<Hit>& method_hits,
                            const RefractionPaths& exact);

}  // namespace occam
