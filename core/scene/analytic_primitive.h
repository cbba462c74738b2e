#pragma once
// The surfaces procedural objects are made of, before tessellation: a sphere, a torus or a box,
// placed by a rigid transform. The same numbers give the mesh that impostors and Embree see and
// the exact surface that analytic ground truth (groundtruth/analytic_tracer.h) intersects.
#include <glm/glm.hpp>

#include "scene/triangle_mesh.h"

namespace occam {

struct AnalyticPrimitive {
  enum class Kind { kSphere, kTorus, kBox };
  Kind kind = Kind::kSphere;
  // Sphere: radius x. Torus about its local y axis: major x, minor y. Box: half extents.
  glm::dvec3 size{1.0};
  glm::dmat4 to_world{1.0};  // rigid placement (rotation and translation), no scale
};

// The primitive as triangles at tessellation `level`: a sphere of 2 level segments and `level`
// rings, a torus of 8 level / 3 segments and `level` sides, a box with `level` squares a side.
TriangleMesh tessellate(const AnalyticPrimitive& shape, int level);

}  // namespace occam
