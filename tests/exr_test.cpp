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

}  // namespace
}  // namespace occam
