#pragma once
// The solid glass of a point whose rays refract: its surface and how rays cross it. Planning
// samples rays through it (experiment/plan/point_rays.h); the refraction stage traces them all
// (experiment/run/refraction_stage.h).
#include <memory>
#include <optional>

#include "experiment/plan/plan.h"
#include "refract/glass_surface.h"
#include "refract/solid_refraction.h"
#include "scene/analytic_primitive.h"
#include "scene/scene.h"

namespace occam {

// The point's index and bounce limit.
SolidRefractionParams solid_refraction_params(const Point& p);
// The closed form of the point's glass where metrics.truth = "analytic" asks for it (a built-in
// sphere or torus), else none.
std::optional<AnalyticPrimitive> point_smooth_glass(const Point& p);
// The point's glass: with metrics.truth = "analytic" a built-in torus is its closed form
// (refract/glass_surface.h), not the mesh that tessellates it; a sphere always is.
std::unique_ptr<GlassSurface> point_glass(const Point& p, const Reflector& glass);

}  // namespace occam
