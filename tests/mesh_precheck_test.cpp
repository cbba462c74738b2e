// Mesh bytes that would make assimp allocate without bound (GLB chunks past the file) or read
// forever (a PLY header with no end), and scenes its post-processing faults on, are refused before
// assimp gets to them; well-formed files pass through to a mesh.
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "support/error_of.h"

#include "scene/mesh_import.h"
#include "scene/mesh_precheck.h"

namespace occam {
namespace {

using testing::error_of;

std::vector<uint8_t> bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>((std::istreambuf_iterator<char>(in)), {});
}

// The regression inputs of fuzz target `target` whose names start with `prefix`, sorted.
std::vector<std::filesystem::path> regression_inputs(const std::string& target,
                                                     const std::string& prefix) {
  std::vector<std::filesystem::path> found;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(OCCAM_TEST_DATA) / "../fuzz/regressions" / target))
    if (entry.path().filename().string().rfind(prefix, 0) == 0) found.push_back(entry.path());
  std::sort(found.begin(), found.end());
  return found;
}

void put_u32(std::vector<uint8_t>& bytes, size_t at, uint32_t value) {
  std::memcpy(bytes.data() + at, &value, 4);  // GLB is little-endian, as this machine
}

const char* const kModels[] = {"assimp:glTF2/BoxTextured-glTF-Binary/BoxTextured.glb",
                               "assimp:glTF2/BoxBadNormals-glTF-Binary/BoxBadNormals.glb",
                               "assimp:glTF/BoxTextured-glTF-Binary/BoxTextured.glb"};

TEST(MeshPrecheck, GlbWellFormedFilesPassAndLoad) {
  for (const char* model : kModels) {
    const std::vector<uint8_t> bytes = bytes_of(resolve_mesh_path(model));
    ASSERT_GT(bytes.size(), 20u) << model;
    EXPECT_NO_THROW(check_glb_structure(bytes, model)) << model;
    if (std::string(model).find("glTF2/") != std::string::npos) {  // no 1.0 GLB from memory
      EXPECT_FALSE(import_mesh_in_process(bytes, "glb").triangles.empty()) << model;
    }
  }
}

TEST(MeshPrecheck, GlbChunksPastTheBytesAreErrorsNamingTheFile) {
  const std::vector<uint8_t> good = bytes_of(resolve_mesh_path(kModels[0]));
  std::vector<uint8_t> long_chunk = good, short_total = good;
  put_u32(long_chunk, 12, uint32_t(0x98078400));  // the JSON chunk's length
  put_u32(short_total, 8, 4);                     // the first chunk is read all the same
  put_u32(short_total, 12, uint32_t(good.size()));
  EXPECT_EQ(error_of([&] { check_glb_structure(long_chunk, "b.glb"); }),
            "b.glb: binary glTF of " + std::to_string(good.size()) +
                " bytes: the chunk at byte 12 claims 2550629376 bytes, past the end (expected a "
                "well-formed GLB file)");
  const std::string first = error_of([&] { check_glb_structure(short_total, "c.glb"); });
  EXPECT_NE(first.find("c.glb: binary glTF of"), std::string::npos) << first;
  EXPECT_NE(first.find("the chunk at byte 12 claims"), std::string::npos) << first;
  std::vector<uint8_t> v1 = good;
  put_u32(v1, 4, 1);
  put_u32(v1, 12, uint32_t(good.size()));
  EXPECT_NE(error_of([&] { check_glb_structure(v1, "d.glb"); }).find("its scene of"),
            std::string::npos);
  // Not GLB at all: left to assimp.
  EXPECT_NO_THROW(check_glb_structure(std::vector<uint8_t>{'{', '}'}, "e.gltf"));
}

// The fuzzer's input that claims a 2.5 GiB JSON chunk in 4 KiB: an error before assimp allocates.
TEST(MeshPrecheck, GlbTheFuzzersHugeChunkIsAnError) {
  const std::vector<std::filesystem::path> inputs = regression_inputs("mesh_glb", "slow-unit-");
  EXPECT_EQ(inputs.size(), 1u);
  for (const std::filesystem::path& input : inputs) {
    const std::string e = error_of([&] { import_mesh_in_process(bytes_of(input), "glb"); });
    EXPECT_NE(e.find("<memory>.glb: binary glTF of"), std::string::npos) << e;
  }
}

// The fuzzer's binary glTFs on which assimp's JSON reading runs past the buffer: a version it
// does not know (1024, 65280) and a glTF 1.0 scene of no bytes. Refused before assimp reads them,
// and a first chunk that is not JSON too.
TEST(MeshPrecheck, GlbWhoseJsonDoesNotOpenAnObjectIsAnError) {
  const std::vector<std::filesystem::path> inputs = regression_inputs("mesh_glb", "bad-json-");
  EXPECT_EQ(inputs.size(), 3u);
  std::vector<std::string> reasons;
  for (const std::filesystem::path& input : inputs) {
    const std::string e = error_of([&] { import_mesh_in_process(bytes_of(input), "glb"); });
    EXPECT_EQ(e.rfind("<memory>.glb: binary glTF of ", 0), 0u) << e;
    reasons.push_back(e.substr(e.find(": ", e.find("bytes")) + 2));
  }
  std::sort(reasons.begin(), reasons.end());
  EXPECT_EQ(reasons, (std::vector<std::string>{
                         "its JSON of 0 bytes at byte 20 does not open an object (expected a "
                         "well-formed GLB file)",
                         "version 1024, where GLB has 1 or 2 (expected a well-formed GLB file)",
                         "version 65280, where GLB has 1 or 2 (expected a well-formed GLB file)"}));
  std::vector<uint8_t> binary_first = bytes_of(resolve_mesh_path(kModels[0]));
  put_u32(binary_first, 16, 0x004E4942);  // "BIN\0"
  EXPECT_NE(error_of([&] {
              check_glb_structure(binary_first, "b.glb");
            }).find("its first chunk is not JSON"),
            std::string::npos);
}

// The fuzzer's inputs that are neither GLB nor JSON, on which assimp's glTF readers read past the
// buffer's end: an error before assimp reads them, as a .glb and as a .gltf.
TEST(MeshPrecheck, GltfThatIsNeitherGlbNorJsonIsAnError) {
  const std::vector<std::filesystem::path> inputs = regression_inputs("mesh_glb", "not-json-");
  EXPECT_EQ(inputs.size(), 3u);
  for (const std::filesystem::path& input : inputs) {
    const std::vector<uint8_t> bytes = bytes_of(input);
    EXPECT_EQ(error_of([&] { import_mesh_in_process(bytes, "glb"); }),
              "<memory>.glb: not a binary glTF: expected the 4 bytes \"glTF\" at its start (a "
              "glTF in JSON is a .gltf file)");
    EXPECT_EQ(error_of([&] { import_mesh_in_process(bytes, "gltf"); }),
              "<memory>.gltf: not a glTF in JSON: expected '{' at byte 0 (a glTF file is a JSON "
              "object)");
  }
  // JSON may open after a byte order mark and whitespace; the format is taken in any case.
  const std::string spaced = "\xEF\xBB\xBF \r\n\t{}";
  EXPECT_NO_THROW(
      check_format_signature(std::vector<uint8_t>(spaced.begin(), spaced.end()), "gltf", "a.gltf"));
  EXPECT_NO_THROW(check_format_signature(std::vector<uint8_t>{'x'}, "obj", "a.obj"));
  EXPECT_NE(error_of([&] {
              check_format_signature(std::vector<uint8_t>{}, "gltf", "e.gltf");
            }).find("expected '{' at byte 0"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              check_format_signature(std::vector<uint8_t>{'{'}, "GLB", "f.GLB");
            }).find("not a binary glTF"),
            std::string::npos);
  // Every glTF 1.0 and 2.0 file of assimp-testmodels passes.
  size_t gltf = 0, glb = 0;
  for (const char* folder : {"assimp:glTF", "assimp:glTF2"})
    for (const std::filesystem::directory_entry& entry :
         std::filesystem::recursive_directory_iterator(resolve_mesh_path(folder))) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".gltf" && ext != ".glb") continue;
      (ext == ".gltf" ? gltf : glb)++;
      EXPECT_NO_THROW(
          check_format_signature(bytes_of(entry.path()), ext.substr(1), entry.path().string()));
    }
  EXPECT_EQ(gltf, 48u);
  EXPECT_EQ(glb, 5u);
}

TEST(MeshPrecheck, PlyFilesOfAssimpTestModelsPassAndLoad) {
  size_t tried = 0;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(resolve_mesh_path("assimp:PLY"))) {
    if (entry.path().extension() != ".ply") continue;
    const std::vector<uint8_t> bytes = bytes_of(entry.path());
    EXPECT_NO_THROW(check_ply_header(bytes, entry.path().string())) << entry.path();
    ++tried;
  }
  EXPECT_GE(tried, 5u);
  EXPECT_FALSE(import_mesh_in_process(bytes_of(resolve_mesh_path("assimp:PLY/Wuson.ply")), "ply")
                   .triangles.empty());
}

// PLY headers on which assimp reads forever (found by the fuzzer): with no end_header at all (one
// whose magic line runs on as "plyglTFformat"), or whose last line reads "seend_header". All are
// errors before assimp starts.
TEST(MeshPrecheck, PlyHeadersWithoutAnEndAreErrors) {
  const std::vector<std::filesystem::path> inputs = regression_inputs("mesh_ply", "timeout-");
  EXPECT_EQ(inputs.size(), 3u);
  for (const std::filesystem::path& input : inputs) {
    const std::string e = error_of([&] { import_mesh_in_process(bytes_of(input), "ply"); });
    EXPECT_NE(e.find("<memory>.ply: PLY file of"), std::string::npos) << e;
    EXPECT_NE(e.find("has no end_header line"), std::string::npos) << e;
  }
  const std::string text = "ply\nformat ascii 1.0\nelement vertex 0\nend_header_not\n";
  const std::vector<uint8_t> bytes(text.begin(), text.end());
  EXPECT_NE(error_of([&] { check_ply_header(bytes, "x.ply"); }).find("x.ply: PLY file of"),
            std::string::npos);
  const std::string ended = "ply\r\nformat ascii 1.0\r\nend_header\r\n";
  EXPECT_NO_THROW(check_ply_header(std::vector<uint8_t>(ended.begin(), ended.end()), "y.ply"));
}

// The fuzzer's .ply that opens with NUL bytes before "ply": assimp's PLY reader takes it and reads
// on past 10 s. A .ply must start with "ply" (every PLY of assimp-testmodels does); so must a file
// loaded by name.
TEST(MeshPrecheck, PlyThatDoesNotStartWithPlyIsAnError) {
  const std::vector<std::filesystem::path> inputs = regression_inputs("mesh_ply", "not-ply-");
  EXPECT_EQ(inputs.size(), 1u);
  for (const std::filesystem::path& input : inputs)
    EXPECT_EQ(error_of([&] { import_mesh_in_process(bytes_of(input), "ply"); }),
              "<memory>.ply: not a PLY file: expected the 3 letters \"ply\" at its start");
  const std::string upper = "PLY\nformat ascii 1.0\nend_header\n";
  EXPECT_NO_THROW(
      check_format_signature(std::vector<uint8_t>(upper.begin(), upper.end()), "PLY", "u.PLY"));
  EXPECT_NE(error_of([&] {
              check_format_signature(std::vector<uint8_t>{'p', 'l'}, "ply", "s.ply");
            }).find("not a PLY file"),
            std::string::npos);
}

// PLY files on which assimp's Triangulate asserted (an abort) and another post-processing step
// faulted (a bus error), found by the fuzzer: read first and post-processed after, validation
// sees the scene the steps would get and refuses it.
TEST(MeshImport, ScenesPostProcessingFaultsOnAreErrors) {
  const std::vector<std::filesystem::path> inputs = regression_inputs("mesh_ply", "crash-");
  EXPECT_EQ(inputs.size(), 2u);
  for (const std::filesystem::path& input : inputs) {
    const std::string e = error_of([&] { import_mesh_in_process(bytes_of(input), "ply"); });
    EXPECT_EQ(e.rfind("<memory>.ply: cannot read mesh: ", 0), 0u) << e;
  }
}

}  // namespace
}  // namespace occam
