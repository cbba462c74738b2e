#pragma once
// Exact visibility from the impostor centre: a point is hidden when the segment from the centre
// to it meets a surface before it. Embree answers, so nothing is quantised to texels.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "groundtruth/embree_tracer.h"

namespace occam {

// How far short of a point a blocking surface must lie, in bounding radii: a point on a surface
// is not hidden by that surface itself (raster samples carry depth error).
inline constexpr double kVisibilityEps = 0.01;

// Per point, the distance from `centre` to the first surface toward it (infinity if none).
std::vector<double> first_surface_from(const EmbreeTracer& tracer, const glm::dvec3& centre,
                                       std::span<const glm::dvec3> points);

// 1 where the first surface lies closer than |point - centre| - eps.
bool blocked(double first_surface, double distance, double eps);

struct Visibility {
  std::vector<double> first_surface;  // per point; its own distance where nothing is in front
  std::vector<uint8_t> hidden;        // blocked(first_surface, distance, eps)
};

// Per point, the first surface toward it from `centre` and whether it is hidden (eps in world
// units). Embree may graze past a point's own surface: then nothing is in front of it.
Visibility visibility_from(const EmbreeTracer& tracer, const glm::dvec3& centre,
                           std::span<const glm::dvec3> points, double eps);

}  // namespace occam
