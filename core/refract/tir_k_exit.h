#pragma once
// The tir_k exit (after Davis & Wyman 2007, "Interactive refractions with total internal
// reflection"): the eye ray enters the glass exactly, and the ray inside is marched through the
// glass's face maps at once. Maps 2j and 2j + 1 bound the glass's j-th span along each texel's
// ray (with one pair, the front and back faces of the paper), so a point is inside where its
// depth lies within a span of its texel; where it leaves the span it meets that span's nearer
// face and refracts out with the face's normal, or reflects totally and is marched again, up to
// k reflections. A path into glass beyond the maps' spans (a third layer when one pair is
// captured) finds no span to march and sends no ray.
#include <span>

#include "refract/glass_face_map.h"
#include "refract/refraction_rays.h"

namespace occam {

// `layers[k]` holds crossing k (capture_glass_faces), all through the same camera; an even
// number of them, two at least.
ExitRays tir_k_exit_rays(const GlassSurface& glass, std::span<const GlassFaceMap* const> layers,
                         const Eye& eye, int resolution, double index, int max_bounces);

}  // namespace occam
