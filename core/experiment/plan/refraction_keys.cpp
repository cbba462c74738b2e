#include "experiment/plan/refraction_keys.h"

#include <fmt/format.h>

#include "cameras/registry.h"
#include "impostor/placement.h"

namespace occam {

void check_face_map_camera(const std::string& camera, CapturePath capture,
                           const SourceLocation& where) {
  const CameraEntry& entry = find_camera(camera, where);
  if (capture != CapturePath::kRaster) return;
  const BoundingSphere unit{{0, 0, 0}, 1.0};
  if (!make_camera<float>(entry, place_camera_at(camera, {0, 0, 4}, unit, 16))
           ->caps()
           .raster_capture)
    throw Error(where, fmt::format("key 'scene.face_map_camera' = \"{}\": the camera declares no "
                                   "raster capture; expected scene.face_map_capture = \"exact\" "
                                   "or a camera with raster capture",
                                   camera));
}

void check_refraction_keys(const std::map<std::string, LocatedValue>& located,
                           const SceneSettings& scene) {
  if (scene.refracts() && scene.exit != ExitMethod::kSingle && scene.reflector == "plane")
    throw Error(located.at("scene.exit").where,
                fmt::format("key 'scene.exit' = \"{}\" follows rays through solid glass, but a "
                            "plane reflector bounds no solid; expected scene.reflector = "
                            "\"sphere\", \"torus\" or a closed mesh, or scene.exit = "
                            "\"single\"",
                            exit_method_name(scene.exit)));
  if (scene.reads_face_maps())
    check_face_map_camera(scene.face_map_camera, scene.face_map_capture,
                          located.at("scene.face_map_camera").where);
}

}  // namespace occam
