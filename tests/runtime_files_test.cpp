// The run-time data folder (core/util/runtime_files.h): found beside the executable in the build
// tree's layout and the installed one, named by OCCAM_DATA_DIR when set, and a clear error naming
// where it looked when it is missing.
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "experiment/report/plot_script.h"
#include "support/data_dir_override.h"
#include "support/error_of.h"
#include "support/scratch_folder.h"
#include "util/runtime_files.h"

namespace occam {
namespace {

using testing::DataDirOverride;
using testing::error_of;

using RuntimeFilesTest = testing::ScratchFolderTest;

TEST_F(RuntimeFilesTest, BuildTreeLayoutIsTheExecutablesOwnFolder) {
  std::filesystem::create_directories(root_ / "build/share/occam");
  // An installed-looking folder one level up must not win over the program's own.
  std::filesystem::create_directories(root_ / "share/occam");
  EXPECT_EQ(data_directory_beside(root_ / "build/occam"), root_ / "build/share/occam");
}

TEST_F(RuntimeFilesTest, InstalledLayoutIsShareBesideBin) {
  std::filesystem::create_directories(root_ / "prefix/bin");
  std::filesystem::create_directories(root_ / "prefix/share/occam");
  EXPECT_EQ(data_directory_beside(root_ / "prefix/bin/occam"), root_ / "prefix/share/occam");
}

TEST_F(RuntimeFilesTest, MissingFolderNamesBothPlacesLookedIn) {
  std::filesystem::create_directories(root_ / "prefix/bin");
  const std::string message = error_of([&] { data_directory_beside(root_ / "prefix/bin/occam"); });
  EXPECT_NE(message.find((root_ / "prefix/bin/share/occam").string()), std::string::npos)
      << message;
  EXPECT_NE(message.find((root_ / "prefix/share/occam").string()), std::string::npos) << message;
  EXPECT_NE(message.find("OCCAM_DATA_DIR"), std::string::npos) << message;
}

TEST_F(RuntimeFilesTest, EnvironmentNamesTheFolder) {
  std::filesystem::create_directories(root_ / "data/docs");
  std::ofstream(root_ / "data/docs/metrics.md") << "# Metrics\n";
  const DataDirOverride env((root_ / "data").string());
  EXPECT_EQ(data_directory(), root_ / "data");
  EXPECT_EQ(runtime_file("docs/metrics.md"), root_ / "data/docs/metrics.md");
}

TEST_F(RuntimeFilesTest, EnvironmentNamingNoFolderIsAnError) {
  const DataDirOverride env((root_ / "nowhere").string());
  const std::string message = error_of([] { data_directory(); });
  EXPECT_NE(message.find("OCCAM_DATA_DIR"), std::string::npos) << message;
  EXPECT_NE(message.find((root_ / "nowhere").string()), std::string::npos) << message;
}

TEST_F(RuntimeFilesTest, MissingFileNamesThePathLookedFor) {
  std::filesystem::create_directories(root_ / "data");
  const DataDirOverride env((root_ / "data").string());
  const std::string message = error_of([] { runtime_file("experiments/plot_results.py"); });
  EXPECT_NE(message.find((root_ / "data/experiments/plot_results.py").string()), std::string::npos)
      << message;
}

// This test program, one folder below the build tree's top, finds the folder the build filled.
TEST(RuntimeFiles, BuildFillsTheFolderBesideItsPrograms) {
  const DataDirOverride env(std::nullopt);
  const std::filesystem::path dir = data_directory();
  EXPECT_EQ(dir, data_directory_beside(executable_path()));
  for (const char* file :
       {"experiments/plot_results.py", "experiments/plot_score.py", "experiments/sequences.py",
        "experiments/suite/VERSION", "docs/metrics.md", "docs/store.md", "spirv/envmap.comp.spv"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / file)) << dir / file;
}

// A data folder without the plot script (a broken install) costs the plots, which the report
// then says failed, not the report of what was computed.
TEST_F(RuntimeFilesTest, AMissingPlotScriptFailsThePlotsNotTheCaller) {
  std::filesystem::create_directories(root_ / "data");
  DataDirOverride data(std::string((root_ / "data").string()));
  bool plotted = true;
  EXPECT_NO_THROW(plotted = run_plot_script("plot_results.py", root_));
  EXPECT_FALSE(plotted);
}

}  // namespace
}  // namespace occam
