#pragma once
// The glass's face maps captured on Vulkan through any registered camera with raster capture, by
// depth peeling (capture/raster_capture.h): crossing 0 is the nearest surface per texel, each
// next crossing the nearest behind the last. The exact capture (refract/glass_face_map.h) is its
// CPU twin.
#include <memory>
#include <string_view>
#include <vector>

#include "refract/glass_face_map.h"
#include "scene/triangle_mesh.h"

namespace occam {
namespace vk {
class Context;
}

// Crossings 0..layers-1 of the closed mesh `glass` through `camera` at `eye`, fitted to
// `bounds`. As the exact capture does, an entering crossing holds nothing where no exit follows
// it, and normals point out of the glass (whatever the mesh's winding).
std::vector<std::unique_ptr<GlassFaceMap>> raster_glass_faces(const vk::Context& context,
                                                              const TriangleMesh& glass,
                                                              const BoundingSphere& bounds,
                                                              const glm::dvec3& eye, int resolution,
                                                              int layers, std::string_view camera,
                                                              const ParamSet& camera_params = {});

}  // namespace occam
