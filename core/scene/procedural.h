#pragma once
// Procedural shapes: analytic stand-ins for real meshes and a sphere at any triangle count for
// scale tests. All are centred at the origin; place them with TriangleMesh::transform.
#include <cstddef>

#include "scene/triangle_mesh.h"

namespace occam {

TriangleMesh make_sphere(double radius, int segments, int rings);
// Each face split into subdivisions^2 quads (1: twelve triangles on eight shared corners).
TriangleMesh make_box(const glm::dvec3& half_extent, int subdivisions = 1);
TriangleMesh make_torus(double major_radius, double minor_radius, int segments, int sides);
// A square in the y = 0 plane facing +y, split into subdivisions^2 quads.
TriangleMesh make_plane(double size, int subdivisions);
// A sphere with smooth radial bumps of relative height `amplitude`, with at least
// `min_triangles` triangles. Bumps make the silhouette non-convex, as real meshes are.
TriangleMesh make_bumpy_sphere(size_t min_triangles, double radius = 1.0, double amplitude = 0.1);

}  // namespace occam
