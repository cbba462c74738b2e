#pragma once
// Mesh files through assimp (OBJ, PLY, glTF and the other formats it reads).
#include <filesystem>
#include <string>

#include "scene/triangle_mesh.h"

namespace occam {

// Resolves "assimp:<path>" to Debian's assimp-testmodels folder; any other name is a file path.
std::filesystem::path resolve_mesh_path(const std::string& name);

// Loads every mesh of the file into one world-space triangle mesh (node transforms applied).
// Throws occam::Error naming the file for a missing, unreadable, malformed or empty file.
TriangleMesh load_mesh(const std::string& name);

}  // namespace occam
