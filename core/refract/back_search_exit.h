#pragma once
// The back_search exit (after Davis & Wyman 2007, one interface): the eye ray enters the glass
// exactly (the eye sees its front surface), and the refracted ray is searched against the
// glass's back-face map by the impostor search (intersect/cpu_intersect.h); it leaves there with
// the map's normal, or total internal reflection ends it (no bounces are followed).
#include "intersect/intersect_params.h"
#include "intersect/method.h"
#include "refract/glass_face_map.h"
#include "refract/refraction_rays.h"

namespace occam {

// The search's settings: any depth behind the back face is a crossing (thickness of a glass
// diameter), bisection to well under a texel.
IntersectParams back_search_params();

ExitRays back_search_exit_rays(const GlassSurface& glass, const GlassFaceMap& back, const Eye& eye,
                               int resolution, double index,
                               const IntersectParams& params = back_search_params());

}  // namespace occam
