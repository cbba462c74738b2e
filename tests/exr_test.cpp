#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include <unistd.h>

#include <gtest/gtest.h>

#include "io/exr.h"
#include "util/error.h"

namespace occam {
namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("occam_test_" + std::to_string(::getpid()) + "_" + name);
}

TEST(Exr, RoundTripIsBitExactWithMetadata) {
  ExrImage image;
  image.width = 37;  // odd sizes catch stride mistakes
  image.height = 23;
  std::mt19937 rng(12111);
  std::uniform_real_distribution<float> u(-1e6f, 1e6f);
  for (const char* name : {"R", "G", "B", "A", "Z", "N.x", "N.y", "N.z", "mask"}) {
    auto& c = image.add_float(name).floats;
    for (float& v : c) v = u(rng);
  }
  // Denormals and signed zero must survive too.
  image.channels[0].floats[0] = std::numeric_limits<float>::denorm_min();
  image.channels[0].floats[1] = -0.0f;
  auto& ids = image.add_uint("object").uints;
  for (uint32_t& v : ids) v = rng();
  image.attributes = {{"occam.camera.position", "[1, 2, 3]"},
                      {"occam.point_id", "3f2a9c"},
                      {"occam.git_revision", "abc"}};

  const auto path = temp_path("roundtrip.exr");
  write_exr(path, image);
  const ExrImage back = read_exr(path);
  std::filesystem::remove(path);

  ASSERT_EQ(back.width, image.width);
  ASSERT_EQ(back.height, image.height);
  ASSERT_EQ(back.channels.size(), image.channels.size());
  for (const ExrChannel& c : image.channels) {
    const ExrChannel* b = back.find(c.name);
    ASSERT_NE(b, nullptr) << c.name;
    ASSERT_EQ(b->type, c.type) << c.name;
    if (c.type == ExrChannel::Type::kFloat)
      EXPECT_EQ(std::memcmp(b->floats.data(), c.floats.data(), c.floats.size() * 4), 0) << c.name;
    else
      EXPECT_EQ(b->uints, c.uints) << c.name;
  }
  for (const auto& [key, value] : image.attributes) {
    ASSERT_TRUE(back.attributes.count(key)) << key;
    EXPECT_EQ(back.attributes.at(key), value) << key;
  }
}

TEST(Exr, GarbageFileIsAClearError) {
  const auto path = temp_path("garbage.exr");
  std::ofstream(path) << "this is not an EXR file";
  try {
    read_exr(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(Exr, WrongChannelSizeIsRejectedAndLeavesNoFile) {
  ExrImage image;
  image.width = 4;
  image.height = 4;
  image.add_float("Z").floats.resize(3);
  const auto path = temp_path("bad.exr");
  EXPECT_THROW(write_exr(path, image), Error);
  EXPECT_FALSE(std::filesystem::exists(path));
}

// Sizes in a file are checked before anything is allocated from them: a header that claims a
// 20001 x 20001 data window is refused with a message, not attempted.
TEST(Exr, AHugeDataWindowIsRefusedBeforeAllocation) {
  ExrImage image;
  image.width = 4;
  image.height = 4;
  image.add_float("Z").floats.assign(16, 1.0f);
  const auto path = temp_path("huge_window.exr");
  write_exr(path, image);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  in.close();
  const std::string key = std::string("dataWindow") + '\0' + "box2i" + '\0';
  const size_t at = bytes.find(key);
  ASSERT_NE(at, std::string::npos);
  const size_t box = at + key.size() + 4;  // after the attribute's size: xMin yMin xMax yMax
  const int32_t huge = 20000;  // 4e8 values: past the reader's limit, within OpenEXR's own checks
  std::memcpy(&bytes[box + 8], &huge, 4);
  std::memcpy(&bytes[box + 12], &huge, 4);
  bytes.append(size_t(1) << 16, '\0');  // room for the line offsets OpenEXR reads on opening
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    read_exr(path);
    ADD_FAILURE() << "a 20001 x 20001 data window was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("over the limit"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace occam
