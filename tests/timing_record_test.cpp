// Whether a finished point's timing serves a run (experiment/run/timing_record.h): at least as long
// batches, as many repeats and as high a bound; a point without a record was not timed.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiment/run/timing_record.h"

namespace occam {
namespace {

TEST(TimingRecord, ServesARunThatAsksForNoMore) {
  MarginalCostOptions asked;
  const nlohmann::json point = {{"timing", timing_record(asked)}};
  EXPECT_TRUE(timed_at_least(point, asked));
  MarginalCostOptions less = asked;
  less.min_batch_ms = 1;
  less.repeats = 1;
  less.max_rays = 1024;
  EXPECT_TRUE(timed_at_least(point, less));
  for (int field = 0; field < 3; ++field) {
    MarginalCostOptions more = asked;
    if (field == 0) more.min_batch_ms *= 2;
    if (field == 1) more.repeats += 2;
    if (field == 2) more.max_rays *= 2;
    EXPECT_FALSE(timed_at_least(point, more)) << field;
    EXPECT_TRUE(timed_at_least({{"timing", timing_record(more)}}, asked)) << field;
  }
  EXPECT_FALSE(timed_at_least(nlohmann::json::object(), less)) << "untimed";
  EXPECT_FALSE(timed_at_least({{"timing", nullptr}}, less));
  EXPECT_FALSE(timed_at_least({{"timing", {{"min_batch_ms", "20"}}}}, less));
}

}  // namespace
}  // namespace occam
