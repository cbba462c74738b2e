#include "scene/mesh_import.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fmt/format.h>
#include <assimp/Importer.hpp>

#include "io/text_file.h"
#include "scene/import_memory.h"
#include "scene/isolated_import.h"
#include "scene/mesh_precheck.h"
#include "util/error.h"

namespace occam {

std::filesystem::path resolve_mesh_path(const std::string& name) {
  constexpr std::string_view kPrefix = "assimp:";
  if (name.rfind(kPrefix, 0) != 0) return name;
  const char* root = std::getenv("OCCAM_ASSIMP_MODELS");
  return std::filesystem::path(root ? root : "/usr/share/assimp/models") /
         name.substr(kPrefix.size());
}

namespace {

constexpr uintmax_t kMaxMeshFileBytes = uintmax_t(2) << 30;
constexpr size_t kMaxMeshTriangles = size_t(64) << 20;  // 64M: about 4 GiB as occam holds them

// Reads with one importer setup for files and memory: points and lines cannot be impostored, so
// they are dropped instead of failing mixed files. The steps run after the read, not within it:
// within, assimp 5.2 validates the scene as the reader left it and then preprocesses it, so the
// steps get a scene no one validated, and on some PLY files (found by tests/fuzz) Triangulate
// aborts on an assertion or another step faults. After it, validation is the first step, on the
// preprocessed scene, and refuses those.
const aiScene* read_scene(Assimp::Importer& importer, const std::string& label,
                          const std::function<const aiScene*(unsigned)>& read) {
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = read(0);
  if (scene && scene->mRootNode && !(scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    scene = importer.ApplyPostProcessing(aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                         aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                                         aiProcess_FindInvalidData);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "assimp gave no reason";
    // assimp catches a failed allocation and reports only its type.
    if (why == "std::bad_alloc") {
      const std::string budget = import_budget_note();
      why = fmt::format(
          "the mesh reader (assimp) ran out of memory on this file (std::bad_alloc{}); expected "
          "a well-formed mesh file",
          budget.empty() ? "" : ", past its " + budget);
    }
    // Points and lines are dropped above, so a point cloud reaches validation with empty meshes.
    const bool no_faces = why.find("no faces") != std::string::npos;
    throw Error(SourceLocation{label},
                no_faces ? "cannot read mesh: it holds points or lines but no triangles (expected "
                           "a triangle mesh; assimp: " +
                               why + ")"
                         : fmt::format("cannot read mesh: {}", why));
  }
  return scene;
}

TriangleMesh mesh_from_scene(const aiScene* scene, const std::string& label,
                             const MeshLoadOptions& options, std::vector<std::string>* warnings);

}  // namespace

std::string mesh_path_problem(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) && !ec) return "mesh file not found";
  return not_a_regular_file(path);
}

TriangleMesh load_mesh(const std::string& name, const MeshLoadOptions& options,
                       std::vector<std::string>* warnings) {
  const std::filesystem::path path = resolve_mesh_path(name);
  if (const std::string problem = mesh_path_problem(path); !problem.empty())
    throw Error(SourceLocation{path.string()},
                problem + " (expected an OBJ, PLY, glTF or other assimp format)");
  std::error_code ec;
  if (const uintmax_t bytes = std::filesystem::file_size(path, ec);
      !ec && bytes > kMaxMeshFileBytes)
    throw Error(
        SourceLocation{path.string()},
        fmt::format("mesh file of {} bytes is over the {} byte limit", bytes, kMaxMeshFileBytes));
  check_file_signature(path);
  return import_isolated(
      path.string(),
      [&](std::vector<std::string>& notes) {
        Assimp::Importer importer;
        const aiScene* scene = read_scene(importer, path.string(), [&](unsigned flags) {
          return importer.ReadFile(path.string(), flags);
        });
        return mesh_from_scene(scene, path.string(), options, &notes);
      },
      warnings, {.address_space_budget = import_budget_for_file(path, options.import_memory_mib)});
}

TriangleMesh load_mesh_from_memory(std::span<const uint8_t> bytes, const std::string& format,
                                   const MeshLoadOptions& options,
                                   std::vector<std::string>* warnings) {
  return import_isolated(
      "<memory>." + format,
      [&](std::vector<std::string>& notes) {
        return import_mesh_in_process(bytes, format, options, &notes);
      },
      warnings,
      {.address_space_budget = import_budget_for_bytes(bytes.size(), options.import_memory_mib)});
}

TriangleMesh import_mesh_in_process(std::span<const uint8_t> bytes, const std::string& format,
                                    const MeshLoadOptions& options,
                                    std::vector<std::string>* warnings) {
  const std::string label = "<memory>." + format;
  if (bytes.size() > kMaxMeshFileBytes)
    throw Error(SourceLocation{label}, "mesh over the size limit");
  precheck_mesh_bytes(bytes, format, label);
  Assimp::Importer importer;
  const aiScene* scene = read_scene(importer, label, [&](unsigned flags) {
    return importer.ReadFileFromMemory(bytes.data(), bytes.size(), flags, format.c_str());
  });
  return mesh_from_scene(scene, label, options, warnings);
}

namespace {

TriangleMesh mesh_from_scene(const aiScene* scene, const std::string& label,
                             const MeshLoadOptions& options, std::vector<std::string>* warnings) {
  size_t faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) faces += scene->mMeshes[m]->mNumFaces;
  if (faces > kMaxMeshTriangles)
    throw Error(SourceLocation{label},
                fmt::format("mesh of {} faces is over the limit of {}", faces, kMaxMeshTriangles));
  // Node transforms are applied here in double, not by assimp in float: a model placed 1e6
  // units out by its node would otherwise be rounded to 1/16 unit before it is normalized.
  std::vector<glm::dvec3> positions;
  TriangleMesh mesh;
  mesh.name = std::filesystem::path(label).filename().string();
  float largest_stored = 0;  // the largest coordinate as the file stores it (float32)
  const std::function<void(const aiNode*, const glm::dmat4&)> visit = [&](const aiNode* node,
                                                                          const glm::dmat4&
                                                                              parent) {
    const aiMatrix4x4& t = node->mTransformation;  // row-major
    glm::dmat4 local(1.0);
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 4; ++col) local[col][row] = double(t[row][col]);
    const glm::dmat4 world = parent * local;
    for (unsigned k = 0; k < node->mNumMeshes; ++k) {
      const aiMesh* am = scene->mMeshes[node->mMeshes[k]];
      const auto base = static_cast<uint32_t>(positions.size());
      for (unsigned v = 0; v < am->mNumVertices; ++v) {
        const aiVector3D& p = am->mVertices[v];
        largest_stored = std::max({largest_stored, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
        positions.emplace_back(world * glm::dvec4(p.x, p.y, p.z, 1.0));
      }
      for (unsigned f = 0; f < am->mNumFaces; ++f) {
        const aiFace& face = am->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines left after triangulation
        mesh.triangles.emplace_back(base + face.mIndices[0], base + face.mIndices[1],
                                    base + face.mIndices[2]);
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], world);
  };
  visit(scene->mRootNode, glm::dmat4(1.0));
  if (mesh.triangles.empty()) throw Error(SourceLocation{label}, "mesh has no triangles");

  Bounds3 box;
  for (const glm::dvec3& p : positions) box.extend(p);
  glm::dvec3 centre(0.0);
  double scale = 1.0;
  if (options.normalize_to_unit_sphere) {
    centre = box.center();
    double radius = 0;
    for (const glm::dvec3& p : positions) radius = std::max(radius, glm::distance(p, centre));
    if (radius > 0) scale = 1.0 / radius;
    // What float32 storage in the file already cost, as a share of the object's size.
    const double ulp = double(std::nextafter(largest_stored, INFINITY) - largest_stored);
    const double rounding = 0.5 * ulp * scale;
    if (warnings && radius > 0 && rounding > 1e-6)
      warnings->push_back(fmt::format(
          "{}: vertices are stored {:.3g} bounding radii from the file's origin; read as float32 "
          "they are rounded to {:.2g} bounding radii, which the ground truth and the impostor "
          "both see (expected a model stored near its own origin: re-export it centred)",
          label, double(largest_stored) * scale, rounding));
  }
  mesh.positions.reserve(positions.size());
  for (const glm::dvec3& p : positions) mesh.positions.emplace_back((p - centre) * scale);
  mesh.validate();
  return mesh;
}

}  // namespace

}  // namespace occam
