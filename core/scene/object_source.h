#pragma once
// Where a scene's object comes from: a mesh file, one of Debian's assimp test models
// (assimp:<path>), or a procedural shape (procedural:<name>). Every object is built at bounding
// radius 1 about the origin, so one descriptor carries across objects.
#include <string>
#include <vector>

#include "scene/triangle_mesh.h"
#include "util/error.h"

namespace occam {

// The names procedural:<name> accepts.
const std::vector<std::string>& procedural_object_names();

// Fails, located at `where`, for a missing mesh file or an unknown procedural name, without
// loading anything.
void check_object(const std::string& object, const SourceLocation& where);

// The object at bounding radius 1 about the origin: procedural, or a mesh file scaled there (in
// double). What loads but loses precision is added to `warnings` when given.
TriangleMesh load_object(const std::string& object, const SourceLocation& where,
                         std::vector<std::string>* warnings = nullptr);

}  // namespace occam
