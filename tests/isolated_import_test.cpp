// Mesh import in a child process: a crash, a hang or an error in the reader ends as an Error
// naming the file, and a good import comes back whole.
#include <signal.h>
#include <unistd.h>

#include <filesystem>

#include <gtest/gtest.h>

#include "support/error_of.h"

#include "scene/isolated_import.h"
#include "scene/mesh_import.h"
#include "scene/procedural.h"
#include "util/error.h"

namespace occam {
namespace {

using testing::error_of;

TEST(IsolatedImport, AGoodImportComesBackWhole) {
  const TriangleMesh sphere = make_sphere(1.0, 16, 8);
  std::vector<std::string> warnings;
  const TriangleMesh back = import_isolated(
      "sphere",
      [&](std::vector<std::string>& notes) {
        notes.push_back("a note");
        return sphere;
      },
      &warnings);
  EXPECT_EQ(back.name, sphere.name);
  ASSERT_EQ(back.positions.size(), sphere.positions.size());
  ASSERT_EQ(back.triangles.size(), sphere.triangles.size());
  for (size_t i = 0; i < back.positions.size(); ++i)
    EXPECT_EQ(back.positions[i], sphere.positions[i]);
  EXPECT_EQ(back.triangles.back(), sphere.triangles.back());
  EXPECT_EQ(warnings, std::vector<std::string>{"a note"});
}

TEST(IsolatedImport, CrashesHangsAndErrorsBecomeErrorsNamingTheFile) {
  const auto crash = [](std::vector<std::string>&) -> TriangleMesh {
    ::raise(SIGSEGV);
    return {};
  };
  const auto hang = [](std::vector<std::string>&) -> TriangleMesh {
    for (;;) ::pause();
  };
  const auto fail = [](std::vector<std::string>&) -> TriangleMesh {
    throw Error(SourceLocation{"bad.obj"}, "cannot read mesh: nonsense");
  };
  const std::string crashed = error_of([&] { import_isolated("bad.obj", crash, nullptr); });
  EXPECT_NE(crashed.find("bad.obj: the mesh reader (assimp) crashed on this file"),
            std::string::npos)
      << crashed;
  const std::string hung = error_of([&] { import_isolated("slow.ply", hang, nullptr, 1); });
  EXPECT_NE(hung.find("slow.ply: the mesh reader (assimp) took over 1 s"), std::string::npos)
      << hung;
  EXPECT_EQ(error_of([&] { import_isolated("bad.obj", fail, nullptr); }),
            "bad.obj: cannot read mesh: nonsense");
}

// Inputs on which assimp itself crashed (found by tests/fuzz): now an error, not the end of occam.
TEST(IsolatedImport, FilesThatCrashedAssimpAreErrors) {
  const std::filesystem::path dir = std::filesystem::path(OCCAM_TEST_DATA) / "../fuzz/regressions";
  size_t tried = 0;
  for (const char* format : {"obj", "gltf"})
    for (const auto& entry :
         std::filesystem::directory_iterator(dir / ("mesh_" + std::string(format)))) {
      if (entry.path().filename().string().rfind("crash-", 0) != 0) continue;
      const auto renamed = std::filesystem::temp_directory_path() /
                           ("occam_crash_" + std::to_string(::getpid()) + "." + format);
      std::filesystem::copy_file(entry.path(), renamed,
                                 std::filesystem::copy_options::overwrite_existing);
      const std::string e = error_of([&] { load_mesh(renamed.string()); });
      EXPECT_NE(e.find(renamed.string()), std::string::npos) << e;
      std::filesystem::remove(renamed);
      ++tried;
    }
  EXPECT_GE(tried, 2u);
}

}  // namespace
}  // namespace occam
