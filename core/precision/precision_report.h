#pragma once
// The rows of the precision table and their Markdown and CSV forms (docs/precision.md).
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "precision/float_precision.h"

namespace occam {

struct PrecisionRow {
  std::string camera;
  std::string parameter_set;  // "defaults", or a name from the camera's contract sets
  std::string axis;
  std::string value;
  FloatPrecision result;
  std::string refused;             // the camera's error when it cannot be built for this case
  int width = 0;                   // the camera's image width
  int pieces = 1;                  // the camera's projective pieces (Camera::capture_passes)
  bool orthographic_axis = false;  // CameraCaps::orthographic_axis
  // The worst pixel's point's distance from the pole in its reference pinhole (px), where the
  // camera has a pole.
  double worst_pixel_from_pole = -1;
};

// Where float32 is enough: pixels within 1e-2 px (1e-5 of the width on images over 1000 px,
// whose own coordinates are that much coarser in float), depths and positions within 1e-5
// relative, ray speeds within 1e-3 relative (they only size steps), and nothing non-finite.
struct Float32Budget {
  static constexpr double kPixel = 1e-2;
  static constexpr double kPixelPerWidth = 1e-5;
  static double pixel(int width) { return std::max(kPixel, kPixelPerWidth * width); }
  static constexpr double kRelative = 1e-5;
  static constexpr double kSpeed = 1e-3;
};
// The quantities of `row` over their budget, comma-separated; empty when float32 is enough.
std::string over_budget(const FloatPrecision& result, int width);

// Every registered camera, each parameter set, every stiff axis; `samples` points per case.
std::vector<PrecisionRow> measure_precision_table(size_t samples, uint64_t seed);

std::string precision_markdown(const std::vector<PrecisionRow>& rows);
std::string precision_csv(const std::vector<PrecisionRow>& rows);

}  // namespace occam
