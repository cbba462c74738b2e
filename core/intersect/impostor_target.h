#pragma once
// What a search method reads: one captured impostor, its pyramid, its camera and its bounds.
#include "cameras/camera.h"
#include "impostor/depth_pyramid.h"
#include "impostor/impostor_image.h"
#include "math/bounds.h"

namespace occam {

struct ImpostorTarget {
  const ImpostorImage& image;
  const DepthPyramid& pyramid;
  const Camera<float>& camera;
  BoundingSphere bounds;  // of the impostored object; rays are clipped to it
  // The billboard's plane, n.x = d: through the object's centre, facing the impostor camera.
  glm::vec3 billboard_normal{0, 0, 1};
  float billboard_offset = 0.0f;
};

// The plane a billboard impostor lies in for `camera` looking at `bounds`.
void set_billboard_plane(ImpostorTarget& target);

}  // namespace occam
