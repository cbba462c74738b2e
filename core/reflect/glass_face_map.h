#pragma once
// One layer of the glass's faces as an impostor (Wyman 2005; Davis & Wyman 2007): per texel of a
// pinhole at the eye, the depth and outward normal of the first surface its ray crosses (the
// front faces) or the second (the back faces, where a ray that entered the glass first leaves
// it). Captured exactly; the impostor search methods read a map as they read any impostor.
#include <memory>

#include "cameras/camera.h"
#include "impostor/depth_pyramid.h"
#include "impostor/impostor_image.h"
#include "intersect/impostor_target.h"
#include "reflect/glass_surface.h"
#include "scene/scene.h"

namespace occam {

enum class GlassLayer {
  kFront,  // the first crossing of each texel's ray
  kBack,   // the second
};

struct GlassFaceMap {
  std::unique_ptr<Camera<float>> camera_f;
  std::unique_ptr<Camera<double>> camera_d;
  ImpostorImage image;  // normal: outward, unit
  DepthPyramid pyramid;
  std::unique_ptr<ImpostorTarget> target;
};

// A pinhole at `eye` fitted to the glass's `bounds`, `resolution` texels a side.
std::unique_ptr<GlassFaceMap> capture_glass_faces(const GlassSurface& glass,
                                                  const BoundingSphere& bounds,
                                                  const glm::dvec3& eye, int resolution,
                                                  GlassLayer layer);

}  // namespace occam
