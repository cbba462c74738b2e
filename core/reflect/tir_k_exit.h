#pragma once
// The tir_k exit (after Davis & Wyman 2007, "Interactive refractions with total internal
// reflection"): the eye ray enters the glass exactly, and the ray inside is marched through the
// glass's front and back face maps at once (a point is inside where its depth lies between the
// two layers of its texel); where it leaves that span it meets the nearer layer and refracts out
// with that layer's normal, or reflects totally and is marched again, up to k reflections.
// Paths that meet a third layer (a torus seen edge on) are beyond what two maps hold: the method
// takes them for exits.
#include "reflect/glass_face_map.h"
#include "reflect/refraction_rays.h"

namespace occam {

ExitRays tir_k_exit_rays(const GlassSurface& glass, const GlassFaceMap& front,
                         const GlassFaceMap& back, const Eye& eye, int resolution, double index,
                         int max_bounces);

}  // namespace occam
