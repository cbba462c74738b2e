#include "scene/mesh_import.h"

#include <cstdlib>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <assimp/Importer.hpp>

#include "util/error.h"

namespace occam {

std::filesystem::path resolve_mesh_path(const std::string& name) {
  constexpr std::string_view kPrefix = "assimp:";
  if (name.rfind(kPrefix, 0) != 0) return name;
  const char* root = std::getenv("OCCAM_ASSIMP_MODELS");
  return std::filesystem::path(root ? root : "/usr/share/assimp/models") /
         name.substr(kPrefix.size());
}

TriangleMesh load_mesh(const std::string& name) {
  const std::filesystem::path path = resolve_mesh_path(name);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(SourceLocation{path.string()},
                "mesh file not found (expected an OBJ, PLY, glTF or other assimp format)");

  Assimp::Importer importer;
  // Points and lines cannot be impostored; drop them instead of failing on mixed files.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                         aiProcess_PreTransformVertices | aiProcess_SortByPType |
                         aiProcess_FindInvalidData | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(path.string(), flags);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    const std::string why = importer.GetErrorString();
    // Points and lines are dropped above, so a point cloud reaches validation with empty meshes.
    const bool no_faces = why.find("no faces") != std::string::npos;
    throw Error(SourceLocation{path.string()},
                no_faces ? "cannot read mesh: it holds points or lines but no triangles (expected "
                           "a triangle mesh; assimp: " +
                               why + ")"
                         : fmt::format("cannot read mesh: {}", why));
  }

  TriangleMesh mesh;
  mesh.name = path.filename().string();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* am = scene->mMeshes[m];
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    for (unsigned v = 0; v < am->mNumVertices; ++v)
      mesh.positions.emplace_back(am->mVertices[v].x, am->mVertices[v].y, am->mVertices[v].z);
    for (unsigned f = 0; f < am->mNumFaces; ++f) {
      const aiFace& face = am->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left after triangulation
      mesh.triangles.emplace_back(base + face.mIndices[0], base + face.mIndices[1],
                                  base + face.mIndices[2]);
    }
  }
  if (mesh.triangles.empty()) throw Error(SourceLocation{path.string()}, "mesh has no triangles");
  mesh.validate();
  return mesh;
}

}  // namespace occam
