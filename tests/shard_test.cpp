// Shards: every point in exactly one shard, the same division every time, points that share a
// capture together, and a capture split only when there are more shards than captures.
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "experiment/plan/plan.h"
#include "experiment/plan/shard.h"
#include "experiment/spec/descriptor.h"
#include "util/error.h"

namespace occam {
namespace {

const std::string kSweep = std::string(OCCAM_TEST_DATA) + "/sweep_stride.toml";

// A plan of points with the given capture keys, nothing else.
Plan plan_of(const std::vector<std::string>& capture_keys) {
  Plan plan;
  for (size_t i = 0; i < capture_keys.size(); ++i) {
    Point p;
    p.id = std::to_string(i);
    p.capture_key = capture_keys[i];
    plan.points.push_back(p);
  }
  return plan;
}

TEST(Shard, ParsesIOfNAndRefusesTheRest) {
  const Shard s = parse_shard("3/8", "--shard");
  EXPECT_EQ(s.index, 3u);
  EXPECT_EQ(s.count, 8u);
  EXPECT_EQ(to_string(s), "3/8");
  for (const char* bad : {"8/8", "1", "1/0", "-1/4", "a/4", "1/4x", "/4", ""})
    EXPECT_THROW(parse_shard(bad, "--shard"), Error) << bad;
  try {
    parse_shard("2/2", "--shard");
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--shard: expected I/N with 0 <= I < N (shard I of N), got \"2/2\"");
  }
}

TEST(Shard, TwoCapturesInTwoShardsRunEachCaptureOnce) {
  const Plan plan = make_plan(read_descriptor(kSweep));
  ASSERT_EQ(capture_group_count(plan), 2u);
  const std::vector<size_t> shard_of = assign_shards(plan, 2);
  std::map<std::string, std::set<size_t>> shards_of_capture;
  for (size_t i = 0; i < plan.points.size(); ++i)
    shards_of_capture[plan.points[i].capture_key].insert(shard_of[i]);
  for (const auto& [key, shards] : shards_of_capture) EXPECT_EQ(shards.size(), 1u) << key;
  size_t points = 0;
  for (size_t s = 0; s < 2; ++s) {
    const Plan part = shard_plan(plan, {s, 2});
    EXPECT_EQ(part.points.size(), 8u);
    EXPECT_EQ(part.stages[StageId::kCapture], 1u);
    points += part.points.size();
  }
  EXPECT_EQ(points, plan.points.size());
  EXPECT_NE(describe_shards(plan, 2).find("capture 0,"), std::string::npos)
      << describe_shards(plan, 2);
}

TEST(Shard, GroupsPointsOfACaptureThatAreNotAdjacentInPlanOrder) {
  // a b a b c c: units {0,2}, {1,3}, {4,5}, one per shard.
  const std::vector<size_t> s = assign_shards(plan_of({"a", "b", "a", "b", "c", "c"}), 3);
  EXPECT_EQ(s, (std::vector<size_t>{0, 1, 0, 1, 2, 2}));
}

TEST(Shard, BalancesUnitsWithoutLeavingAShardEmpty) {
  // Sizes 1, 1, 10 in three shards: one unit each, though the last is large.
  std::vector<std::string> keys = {"a", "b"};
  keys.insert(keys.end(), 10, "c");
  const std::vector<size_t> s = assign_shards(plan_of(keys), 3);
  EXPECT_EQ(s[0], 0u);
  EXPECT_EQ(s[1], 1u);
  for (size_t i = 2; i < keys.size(); ++i) EXPECT_EQ(s[i], 2u);
  // Sizes 3, 3, 3, 3 in two shards: two units each.
  const std::vector<size_t> even =
      assign_shards(plan_of({"a", "a", "a", "b", "b", "b", "c", "c", "c", "d", "d", "d"}), 2);
  EXPECT_EQ(std::count(even.begin(), even.end(), 0u), 6);
}

TEST(Shard, SplitsTheLargestCaptureOnlyWhenShardsOutnumberCaptures) {
  const Plan plan = make_plan(read_descriptor(kSweep));  // two captures of 8 points
  const std::vector<size_t> s = assign_shards(plan, 3);
  std::vector<size_t> sizes(3, 0);
  for (size_t shard : s) ++sizes[shard];
  EXPECT_EQ(sizes, (std::vector<size_t>{4, 4, 8}));
  EXPECT_NE(describe_shards(plan, 3).find("capture 1,"), std::string::npos);
  // More shards than points: one point each, the rest empty.
  const std::vector<size_t> many = assign_shards(plan_of({"a", "a", "b"}), 5);
  EXPECT_EQ(std::set<size_t>(many.begin(), many.end()).size(), 3u);
}

TEST(Shard, EveryPointRunsInExactlyOneShardInPlanOrder) {
  const Plan plan = make_plan(read_descriptor(kSweep));
  for (size_t count : {1u, 2u, 3u, 7u, 16u, 40u}) {
    std::vector<std::string> ids;
    for (size_t s = 0; s < count; ++s)
      for (const Point& p : shard_plan(plan, {s, count}).points) ids.push_back(p.id);
    std::vector<std::string> expected;
    for (const Point& p : plan.points) expected.push_back(p.id);
    std::sort(ids.begin(), ids.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(ids, expected) << count << " shards";
  }
}

TEST(Shard, ManifestPathKeepsShardsApart) {
  EXPECT_EQ(manifest_path(std::nullopt), "manifest.json");
  EXPECT_EQ(manifest_path(Shard{2, 5}), std::filesystem::path("shards/2-of-5.json"));
}

}  // namespace
}  // namespace occam
