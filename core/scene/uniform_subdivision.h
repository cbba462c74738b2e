#pragma once
// Uniform subdivision of a triangle mesh: every edge cut into `splits` equal parts and every
// triangle into splits² flat ones on the same plane, so the surface stays exactly the input's
// (no smoothing) while the triangle count grows. Used to scale a real mesh to a given triangle
// count without instancing copies (bench/bench_scenes.h).
#include <cstddef>

#include "scene/triangle_mesh.h"

namespace occam {

// The mesh with each edge split into `splits` equal parts (2: the 1-to-4 midpoint split).
// Triangles sharing an edge by index share its new vertices, and an edge's points depend on its
// two end positions alone (not on which triangle asks), so a closed mesh stays closed and
// crack-free. Throws occam::Error for splits < 1 or when the result exceeds 32-bit indices.
TriangleMesh subdivide_uniform(const TriangleMesh& mesh, int splits);

// The fewest splits for which subdivide_uniform turns `triangles` into at least `min_triangles`
// (1 when there are already enough). Throws occam::Error for an empty mesh.
int splits_for_triangles(size_t triangles, size_t min_triangles);

}  // namespace occam
