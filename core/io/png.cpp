#include "io/png.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <png.h>

#include "io/atomic_file.h"
#include "util/error.h"

namespace occam {
namespace {

uint8_t to_byte(float v) {
  return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

float linear_to_srgb(float c) {
  c = std::clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

void write_rgb8(const std::filesystem::path& path, int width, int height,
                const std::vector<uint8_t>& bytes) {
  write_atomically(path, [&](const std::filesystem::path& temp) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = png_uint_32(width);
    image.height = png_uint_32(height);
    image.format = PNG_FORMAT_RGB;
    if (!png_image_write_to_file(&image, temp.c_str(), 0, bytes.data(), 0, nullptr))
      throw Error(SourceLocation{path.string()}, std::string("cannot write PNG: ") + image.message);
  });
}

}  // namespace

glm::vec3 false_colour(float t) {
  // Dark blue -> teal -> green -> yellow: monotone in lightness, readable in grey print.
  static constexpr std::array<glm::vec3, 5> kStops = {
      glm::vec3(0.07f, 0.04f, 0.33f), glm::vec3(0.13f, 0.36f, 0.55f),
      glm::vec3(0.13f, 0.57f, 0.55f), glm::vec3(0.45f, 0.80f, 0.30f),
      glm::vec3(0.99f, 0.91f, 0.15f)};
  if (!std::isfinite(t)) return glm::vec3(0.0f);
  const float x = std::clamp(t, 0.0f, 1.0f) * float(kStops.size() - 1);
  const int i = std::min(int(x), int(kStops.size()) - 2);
  return glm::mix(kStops[i], kStops[i + 1], x - float(i));
}

void write_png_rgb(const std::filesystem::path& path, int width, int height,
                   std::span<const glm::vec3> rgb) {
  std::vector<uint8_t> bytes(size_t(width) * height * 3);
  for (size_t i = 0; i < size_t(width) * height; ++i)
    for (int k = 0; k < 3; ++k)
      bytes[3 * i + k] = to_byte(linear_to_srgb(std::isfinite(rgb[i][k]) ? rgb[i][k] : 0.0f));
  write_rgb8(path, width, height, bytes);
}

void write_png_false_colour(const std::filesystem::path& path, int width, int height,
                            std::span<const float> values, float lo, float hi) {
  std::vector<uint8_t> bytes(size_t(width) * height * 3);
  const float span = hi > lo ? hi - lo : 1.0f;
  for (size_t i = 0; i < size_t(width) * height; ++i) {
    const float v = values[i];
    const glm::vec3 c = std::isfinite(v) ? false_colour((v - lo) / span) : glm::vec3(0.0f);
    for (int k = 0; k < 3; ++k) bytes[3 * i + k] = to_byte(c[k]);
  }
  write_rgb8(path, width, height, bytes);
}

}  // namespace occam
