#pragma once
// Subdivision of a mesh for raster capture through a non-linear camera: triangles are bisected
// until rasterizing linearly between projected vertices stays within an image-space bound.
#include <cstdint>
#include <vector>

#include "cameras/camera.h"
#include "scene/triangle_mesh.h"

namespace occam {

struct SubdivisionOptions {
  // |true projection of an edge's midpoint - where the rasterizer draws it| (it interpolates
  // 1/depth affinely in the image: subdivided cameras' clip positions carry w = depth)
  float max_error_px = 0.5f;
  float min_edge = 1e-6f;     // world length below which an edge is not split further
  float min_edge_px = 0.25f;  // nor below this image length, to first order (ray_speed)
  size_t max_triangles = 8u << 20;
};

struct SubdivisionResult {
  TriangleMesh mesh;
  std::vector<uint32_t> parent;  // input triangle of each output triangle
  size_t dropped = 0;            // output triangles left out: a vertex outside the camera's domain,
                                 // or an edge still over the bound at min_edge (across the pole)
  float max_error_px = 0;        // the largest midpoint error among the triangles kept
};

// Splits each edge whose midpoint error exceeds the bound, one edge at a time (inside the
// triangles the error may exceed it: tests/adaptive_subdivision_test.cpp holds it under 2x). The
// decision depends on the edge alone, so neighbours split shared edges alike and no cracks open.
// Throws past max_triangles, naming the bound.
SubdivisionResult subdivide_for_camera(const TriangleMesh& mesh, const Camera<float>& camera,
                                       const SubdivisionOptions& options = {});

}  // namespace occam
