#pragma once
// Mesh files through assimp (OBJ, PLY, glTF and the other formats it reads).
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "scene/triangle_mesh.h"

namespace occam {

// Resolves "assimp:<path>" to Debian's assimp-testmodels folder; any other name is a file path.
std::filesystem::path resolve_mesh_path(const std::string& name);

// Why `path` cannot be a mesh file ("mesh file not found", "is a folder", "is a character device,
// not a regular file", ...); "" when it is a regular file.
std::string mesh_path_problem(const std::filesystem::path& path);

struct MeshLoadOptions {
  // Scale and move to the unit sphere at the origin, in double before the float conversion.
  bool normalize_to_unit_sphere = false;
  // The import child's address-space budget in MiB; 0 derives it from the file's size
  // (scene/import_memory.h).
  int64_t import_memory_mib = 0;
};

// Loads every mesh of the file into one world-space triangle mesh (node transforms applied in
// double). Throws occam::Error naming the file for a missing, unreadable, malformed or empty
// file; what loads but loses precision is added to `warnings` when given.
TriangleMesh load_mesh(const std::string& name, const MeshLoadOptions& options = {},
                       std::vector<std::string>* warnings = nullptr);
// The same from a file's bytes; `format` is its extension ("obj", "ply", "gltf", "glb", "dae").
TriangleMesh load_mesh_from_memory(std::span<const uint8_t> bytes, const std::string& format,
                                   const MeshLoadOptions& options = {},
                                   std::vector<std::string>* warnings = nullptr);
// What load_mesh_from_memory's child process runs, run in this process instead: nothing stops
// assimp crashing, hanging or growing on a malformed file (scene/isolated_import.h). For callers
// that guard the process themselves, as a fuzzer does with its own time and memory limits.
TriangleMesh import_mesh_in_process(std::span<const uint8_t> bytes, const std::string& format,
                                    const MeshLoadOptions& options = {},
                                    std::vector<std::string>* warnings = nullptr);

}  // namespace occam
