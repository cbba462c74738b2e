#pragma once
// One layer of the glass's faces as an impostor (Wyman 2005; Davis & Wyman 2007): per texel of a
// camera at the eye, the depth and outward normal of the first surface its ray crosses (the
// front faces), the second (the back faces, where a ray that entered the glass first leaves it)
// or a later one. Captured exactly here, through any registered camera; on Vulkan by depth
// peeling in refract/glass_face_raster.h. The impostor search methods read a map as they read
// any impostor.
#include <memory>
#include <string_view>

#include "impostor/impostor.h"
#include "params/param.h"
#include "refract/glass_surface.h"

namespace occam {

// Which crossing of each texel's ray a map holds: 0 the front faces, 1 the back faces, k the
// (k+1)th crossing (depth peeling, for solids the eye sees through more than once).
enum GlassLayer : int { kFrontFaces = 0, kBackFaces = 1 };

// A face map is an impostor of the glass whose image holds one crossing (normal: outward, unit).
using GlassFaceMap = Impostor;

// `camera` at `eye` fitted to the glass's `bounds`, `resolution` texels a side, holding crossing
// `layer` (>= 0) where the texel's ray enters and leaves the glass that often: an entering
// crossing with no exit after it (a ray that touches the glass) holds nothing.
// `camera_params` are set over the placement's (a SPOC's profile, say).
std::unique_ptr<GlassFaceMap> capture_glass_faces(const GlassSurface& glass,
                                                  const BoundingSphere& bounds,
                                                  const glm::dvec3& eye, int resolution, int layer,
                                                  std::string_view camera = "pinhole",
                                                  const ParamSet& camera_params = {});

// What both captures share: the map's camera, placed at the eye and fitted to the glass.
ImpostorDescription glass_face_description(std::string_view camera, const BoundingSphere& bounds,
                                           const glm::dvec3& eye, int resolution,
                                           const ParamSet& camera_params);
// The bounds a map's search clips rays to: the glass's with a margin, so that a ray reaches past
// a face that lies on them (a sphere's) and its crossing is seen.
BoundingSphere glass_face_search_bounds(const BoundingSphere& bounds);

}  // namespace occam
