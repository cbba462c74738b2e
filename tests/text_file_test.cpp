// A file a user names is read only when it is a regular file, and only up to a bound: a device, a
// FIFO or a folder is refused by what it is, without opening it, and a failed read says why.
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/error_of.h"

#include "experiment/spec/descriptor.h"
#include "io/text_file.h"

namespace occam {
namespace {

using testing::error_of;

class TextFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("occam_text_file_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(TextFileTest, WhatIsNotARegularFileIsNamedForWhatItIs) {
  const std::filesystem::path fifo = dir_ / "fifo.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Were the FIFO opened for reading, this would wait for a writer that never comes.
  EXPECT_EQ(error_of([&] { read_descriptor(fifo.string()); }),
            fifo.string() +
                ": is a FIFO (named pipe), not a regular file; expected an experiment "
                "descriptor (.toml file)");
  EXPECT_EQ(not_a_regular_file("/dev/zero"), "is a character device, not a regular file");
  EXPECT_EQ(not_a_regular_file(dir_), "is a folder");
  EXPECT_EQ(not_a_regular_file(dir_ / "none.toml"), "cannot read it: No such file or directory");
}

TEST_F(TextFileTest, AnUnreadablePathGivesTheSystemsReason) {
  std::ofstream(dir_ / "file") << "x";
  const std::string below_a_file = (dir_ / "file" / "exp.toml").string();
  EXPECT_EQ(error_of([&] { read_descriptor(below_a_file); }),
            below_a_file +
                ": cannot read it: Not a directory; expected an experiment descriptor "
                "(.toml file)");
}

TEST_F(TextFileTest, ATextFileIsReadUpToItsBound) {
  const std::filesystem::path file = dir_ / "long.toml";
  std::ofstream(file) << std::string(100, '#');
  EXPECT_EQ(read_text_file(file, 100, "a note"), std::string(100, '#'));
  EXPECT_EQ(error_of([&] { read_text_file(file, 99, "a note"); }),
            file.string() + ": over the 99 bytes limit; expected a note");
  std::ofstream(file) << std::string((size_t(4) << 20) + 1, '#');
  EXPECT_NE(error_of([&] { read_descriptor(file.string()); })
                .find(": over the 4 MiB (4194304 bytes) limit; expected an experiment "
                      "descriptor (.toml file)"),
            std::string::npos);
}

}  // namespace
}  // namespace occam
