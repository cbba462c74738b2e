#pragma once
// A point's eye, reflector and secondary rays: what its stages trace, and what planning samples
// to check that an eye sees the object in the reflector.
#include <glm/glm.hpp>

#include "experiment/plan/plan.h"
#include "groundtruth/embree_tracer.h"
#include "reflect/secondary_rays.h"
#include "scene/scene.h"

namespace occam {

// The point's reflector, and its eye (scene.eye) aimed at the specular point, into `scene`.
void place_reflector_and_eye(const Point& p, Scene& scene);
// The point's eye at `position` aimed at the specular point of `reflector`.
Eye aimed_eye(const Point& p, const Reflector& reflector, const glm::dvec3& position);
// The share of a 32x32 sample of the secondary rays of an eye at `eye` that hit the object
// (traced by `object`): 0 means the reflector shows that eye nothing of it.
double share_of_rays_hitting(const Point& p, const glm::dvec3& eye, const EmbreeTracer& object);
// The rays whose hits are the point's ground truth (reflected, bent once, or leaving the glass on
// the exact paths) for `eye` in the `resolution` squared image; `object` traces the exact paths.
SecondaryRays truth_rays(const Point& p, const Reflector& reflector, const Eye& eye, int resolution,
                         const EmbreeTracer& object);

}  // namespace occam
