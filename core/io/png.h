#pragma once
// PNG previews for people: tone-mapped colour and false-colour maps of depth and error. The
// numbers live in the EXR files; these are for looking at.
#include <filesystem>
#include <span>

#include <glm/glm.hpp>

namespace occam {

// Linear RGB -> sRGB 8-bit; values above 1 are clamped (the images here are albedo-shaded).
void write_png_rgb(const std::filesystem::path& path, int width, int height,
                   std::span<const glm::vec3> rgb);

// Maps [lo, hi] through a perceptual colour ramp; non-finite values (no sample) show as black.
void write_png_false_colour(const std::filesystem::path& path, int width, int height,
                            std::span<const float> values, float lo, float hi);

// The ramp itself, t in [0, 1] -> linear-ish display colour in [0, 1].
glm::vec3 false_colour(float t);

}  // namespace occam
