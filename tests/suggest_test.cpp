#include "util/suggest.h"

#include <gtest/gtest.h>

namespace occam {
namespace {

TEST(DidYouMean, ATransposedLetterSuggestsTheKeyNotAShortKeyItContains) {
  EXPECT_EQ(did_you_mean("eye_resolutoin", {"object", "eye", "eye_resolution", "rays"}),
            " (did you mean 'eye_resolution'?)");
}

TEST(DidYouMean, AnElaboratedNameStillSuggestsTheNameItContains) {
  EXPECT_EQ(did_you_mean("mesh_file", {"mesh", "scale"}), " (did you mean 'mesh'?)");
  EXPECT_EQ(did_you_mean("hierarchial", {"curve", "hierarchical"}),
            " (did you mean 'hierarchical'?)");
  EXPECT_EQ(did_you_mean("zzzzzz", {"mesh", "scale"}), "");
}

}  // namespace
}  // namespace occam
