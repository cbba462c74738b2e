// The band of the scene's reference: coverage edges and depth steps, widened by its half width.
#include <gtest/gtest.h>

#include "metrics/silhouette_band.h"

namespace occam {
namespace {

// A 16 x 16 image: columns 4..11 covered, at depth 1 left of column 8 and 2 from column 8 on.
ImpostorImage step_image(float far_depth) {
  ImpostorImage im(16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 4; x < 12; ++x) {
      const size_t t = size_t(y) * 16 + x;
      im.object[t] = 1;
      im.depth[t] = x < 8 ? 1.0f : far_depth;
    }
  return im;
}

std::vector<int> band_columns(const std::vector<uint8_t>& mask, int row) {
  std::vector<int> columns;
  for (int x = 0; x < 16; ++x)
    if (mask[size_t(row) * 16 + x]) columns.push_back(x);
  return columns;
}

TEST(SilhouetteBand, CoverageEdgesAndDepthStepsAboveTheThreshold) {
  const ImpostorImage im = step_image(2.0f);
  // Edges: both sides of each coverage change (3|4, 11|12) and of the depth step (7|8).
  EXPECT_EQ(band_columns(edge_texels(im, 0.5f), 5), (std::vector<int>{3, 4, 7, 8, 11, 12}));
  // A step below the threshold is no edge.
  EXPECT_EQ(band_columns(edge_texels(im, 1.5f), 5), (std::vector<int>{3, 4, 11, 12}));
}

TEST(SilhouetteBand, WidensByTheHalfWidthInEveryDirection) {
  const ImpostorImage im = step_image(2.0f);
  EXPECT_EQ(band_columns(silhouette_band(im, 0.5f, 1), 5),
            (std::vector<int>{2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13}));
  EXPECT_EQ(band_columns(silhouette_band(im, 1.5f, 2), 0),
            (std::vector<int>{1, 2, 3, 4, 5, 6, 9, 10, 11, 12, 13, 14}));
  EXPECT_EQ(band_columns(silhouette_band(im, 1.5f, 0), 9), (std::vector<int>{3, 4, 11, 12}));
  // Rows: a single covered texel's band is a (2k + 2)-square around it.
  ImpostorImage dot(16, 16);
  dot.object[size_t(8) * 16 + 8] = 1;
  const std::vector<uint8_t> band = silhouette_band(dot, 1.0f, 1);
  size_t n = 0;
  for (uint8_t b : band) n += b;
  EXPECT_EQ(n, 5u * 5u - 4u);  // edges form a plus of 5; widened by 1 it fills a 5x5 less corners
}

}  // namespace
}  // namespace occam
