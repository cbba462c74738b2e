#pragma once
// Where a scene's object comes from: a mesh file, one of Debian's assimp test models
// (assimp:<path>), or a procedural shape (procedural:<name>). Every object is built about the
// unit sphere at the origin (meshes scaled there, procedural shapes sized so by default), so one
// descriptor carries across objects.
#include <optional>
#include <string>
#include <vector>

#include "scene/analytic_primitive.h"
#include "scene/shape_parameters.h"
#include "scene/triangle_mesh.h"
#include "util/error.h"

namespace occam {

// The names procedural:<name> accepts.
const std::vector<std::string>& procedural_object_names();

// Fails, located at `where`, for a missing mesh file or an unknown procedural name, without
// loading anything; the error names `key` and what it expects besides an object.
void check_object(const std::string& object, const SourceLocation& where,
                  std::string_view key = "scene.object", std::string_view also_expected = "");

// A procedural object's exact surface and the tessellation level its mesh uses.
struct ProceduralPart {
  AnalyticPrimitive shape;
  int level;
};

// The exact surfaces of a procedural object (what its mesh tessellates) with sizes from `shape`,
// for analytic ground truth; none for mesh files and shapes with no closed form.
std::optional<std::vector<ProceduralPart>> analytic_object(const std::string& object,
                                                           const ShapeParams& shape = {});
// The procedural names that have exact surfaces (analytic_object answers for them).
std::vector<std::string> analytic_object_names();
// Their surfaces alone; empty where there are none.
std::vector<AnalyticPrimitive> analytic_shapes(const std::string& object,
                                               const ShapeParams& shape = {});

// The object: procedural, sized by `shape` (about the unit sphere by default), or a mesh file
// scaled to bounding radius 1 about the origin (in double). What loads but loses precision is added
// to `warnings` when given. `import_memory_mib` is the mesh import's budget (MeshLoadOptions).
TriangleMesh load_object(const std::string& object, const SourceLocation& where,
                         std::vector<std::string>* warnings = nullptr,
                         const ShapeParams& shape = {}, int64_t import_memory_mib = 0);

}  // namespace occam
