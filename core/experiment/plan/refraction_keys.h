#pragma once
// Planning's checks of the keys of a point whose rays refract into solid glass: what would fail
// only at its refraction stage
// (experiment/run/refraction_stage.h).
#include <map>
#include <string>

#include "experiment/spec/point_settings.h"
#include "params/param.h"

namespace occam {

// Fails, located at `where`, for a face-map camera that is not registered, or that cannot raster
// capture when `capture` is kRaster.
void check_face_map_camera(const std::string& camera, CapturePath capture,
                           const SourceLocation& where);

// Planning's checks of a point's refraction keys, at their places: an exit that follows rays
// through a plane, the face-map camera.
void check_refraction_keys(const std::map<std::string, LocatedValue>& located,
                           const SceneSettings& scene);

}  // namespace occam
