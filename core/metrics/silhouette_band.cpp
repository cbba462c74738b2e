#include "metrics/silhouette_band.h"

#include <cmath>

namespace occam {
namespace {

// Max filter over a window of 2 * k + 1 texels along rows (or columns).
void dilate_lines(std::vector<uint8_t>& mask, int width, int height, int k, bool rows) {
  const std::vector<uint8_t> in = mask;
  const int lines = rows ? height : width, length = rows ? width : height;
  for (int l = 0; l < lines; ++l) {
    auto at = [&](int i) { return rows ? size_t(l) * width + i : size_t(i) * width + l; };
    int last = -k - 1;  // the last set texel at or before i + k
    for (int i = 0, j = 0; i < length; ++i) {
      for (; j < length && j <= i + k; ++j)
        if (in[at(j)]) last = j;
      mask[at(i)] = last >= i - k;
    }
  }
}

}  // namespace

std::vector<uint8_t> edge_texels(const ImpostorImage& im, float depth_jump) {
  std::vector<uint8_t> edge(im.size(), 0);
  auto differs = [&](size_t a, size_t b) {
    if (im.covered(a) != im.covered(b)) return true;
    return im.covered(a) && std::abs(im.depth[a] - im.depth[b]) > depth_jump;
  };
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const size_t t = size_t(y) * im.width + x;
      if (x + 1 < im.width && differs(t, t + 1)) edge[t] = edge[t + 1] = 1;
      if (y + 1 < im.height && differs(t, t + im.width)) edge[t] = edge[t + im.width] = 1;
    }
  return edge;
}

std::vector<uint8_t> silhouette_band(const ImpostorImage& im, float depth_jump, int half_width) {
  std::vector<uint8_t> band = edge_texels(im, depth_jump);
  // A square window is separable: rows, then columns.
  dilate_lines(band, im.width, im.height, half_width, true);
  dilate_lines(band, im.width, im.height, half_width, false);
  return band;
}

}  // namespace occam
