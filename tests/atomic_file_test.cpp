// A file that cannot be written says why (the system's reason), and the earlier file stays.
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "support/error_of.h"

#include "io/atomic_file.h"

namespace occam {
namespace {

using testing::error_of;

// A file-size limit stands in for a full disk (the tests may run as root, whom a read-only
// folder does not stop): the write fails with EFBIG instead of ENOSPC, through the same path.
TEST(AtomicFile, AFailedWriteGivesTheReasonAndKeepsTheEarlierFile) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("occam_atomic_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "plan.json";
  write_text_atomically(file, "earlier\n");
  rlimit before{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &before), 0);
  rlimit small = before;
  small.rlim_cur = 4;
  const auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string e = error_of([&] { write_text_atomically(file, "a longer text\n"); });
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &before), 0);
  ::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(e, file.string() + ": cannot write file: File too large");
  std::stringstream kept;
  kept << std::ifstream(file).rdbuf();
  EXPECT_EQ(kept.str(), "earlier\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);  // no temporary left
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace occam
