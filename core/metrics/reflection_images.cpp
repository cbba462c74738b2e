#include "metrics/reflection_images.h"

#include <limits>

#include "io/exr.h"
#include "io/png.h"
#include "metrics/reflection_metrics.h"

namespace occam {

void write_reflection_images(const std::filesystem::path& stem, int width, int height,
                             const std::vector<glm::vec3>& image,
                             const std::vector<float>* position_error,
                             std::map<std::string, std::string> attributes,
                             const std::filesystem::path& error_png, float error_max) {
  ExrImage exr;
  exr.width = width;
  exr.height = height;
  for (int k = 0; k < 3; ++k) {
    auto& c = exr.add_float(std::string(1, "RGB"[k])).floats;
    for (size_t i = 0; i < image.size(); ++i) c[i] = image[i][k];
  }
  std::vector<float> shown;  // the error where valid, NaN (black) elsewhere
  if (position_error) {
    // The error only where both hit; the mask says where, so no value stands for "none".
    attributes["occam.position_error"] =
        "bounding radii where position_error_valid is 1; -1 elsewhere";
    std::vector<float> valid(position_error->size());
    shown.assign(position_error->size(), std::numeric_limits<float>::quiet_NaN());
    for (size_t i = 0; i < valid.size(); ++i) {
      valid[i] = (*position_error)[i] != MethodMetrics::kNoPositionError ? 1.0f : 0.0f;
      if (valid[i] != 0.0f) shown[i] = (*position_error)[i];
    }
    exr.add_float("position_error").floats = *position_error;  // add_float may move channels
    exr.add_float("position_error_valid").floats = std::move(valid);
  }
  exr.attributes = std::move(attributes);
  write_exr(stem.string() + ".exr", exr);
  write_png_rgb(stem.string() + ".png", width, height, image);
  if (position_error && !error_png.empty())
    write_png_false_colour(error_png, width, height, shown, 0.0f, error_max);
}

}  // namespace occam
