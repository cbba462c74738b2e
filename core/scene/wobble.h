#pragma once
// A procedural deformation over frames ([scene.motion] kind = "wobble"): each vertex moves along
// its rest normal by amplitude * (sin(wavenumber * y + rate * frame) - sin(wavenumber * y)), a
// ripple travelling along y measured from the rest shape, so frame 0 is the mesh itself. Units
// are those of the mesh (objects are scaled to bounding radius 1).
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "scene/triangle_mesh.h"

namespace occam {

struct Wobble {
  double amplitude = 0;   // along the normals
  double wavenumber = 0;  // radians per unit of y
  double rate = 0;        // radians per frame
};

// Area-weighted vertex normals of the mesh, shared by vertices at the same position (zero for a
// vertex of degenerate triangles only).
std::vector<glm::dvec3> vertex_normals(const TriangleMesh& mesh);

// Where the rest vertex `position` with rest normal `normal` is at `frame`.
glm::dvec3 wobbled_position(const Wobble& w, const glm::dvec3& position, const glm::dvec3& normal,
                            size_t frame);

// The mesh at `frame`: the same triangles, the vertices moved; `normals` are the rest mesh's
// vertex_normals.
TriangleMesh wobbled(const TriangleMesh& mesh, const std::vector<glm::dvec3>& normals,
                     const Wobble& w, size_t frame);

}  // namespace occam
