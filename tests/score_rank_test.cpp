// The score's ranking on made-up points: the Pareto front, the coverage-against-time area, the
// floor that keeps fast non-answers off the front, and the ranking without timing.
#include <gtest/gtest.h>

#include "experiment/score/score_rank.h"

namespace occam {
namespace {

ScorePoint point(const std::string& scene, const std::string& camera, double coverage, double ns) {
  ScorePoint p;
  p.scene = scene;
  p.camera = camera;
  p.coverage = coverage;
  p.ns_per_ray = ns;
  return p;
}

TEST(ScoreRank, TheFrontHoldsWhatNothingBeatsOnBothAxes) {
  // (time, error): a fast poor point, a slow good one, one beaten by both, and a tie.
  const std::vector<double> time = {1, 10, 20, 10};
  const std::vector<double> error = {0.5, 0.1, 0.3, 0.1};
  const std::vector<bool> front = pareto_front(time, error, {true, true, true, true});
  EXPECT_EQ(front, (std::vector<bool>{true, true, false, true}));
  // An ineligible point neither joins the front nor beats anyone.
  EXPECT_EQ(pareto_front(time, error, {false, true, true, true}),
            (std::vector<bool>{false, true, false, true}));
}

TEST(ScoreRank, TheAreaIsTheBestCoverageWithinEachTimeBudgetOverLogTime) {
  // Coverage 0.5 from t = 1, 0.9 from t = 100, on [1, 10000]: half the log axis each.
  EXPECT_NEAR(coverage_time_area({1, 100}, {0.5, 0.9}, 1, 10000), 0.7, 1e-12);
  // Nothing before the first point: 0 over [1, 100], then 0.8.
  EXPECT_NEAR(coverage_time_area({100}, {0.8}, 1, 10000), 0.4, 1e-12);
  // A slower, worse point adds nothing.
  EXPECT_NEAR(coverage_time_area({1, 100, 1000}, {0.5, 0.9, 0.6}, 1, 10000), 0.7, 1e-12);
  // No time span: the best coverage.
  EXPECT_DOUBLE_EQ(coverage_time_area({1, 1}, {0.2, 0.6}, 1, 1), 0.6);
}

TEST(ScoreRank, AFastCameraThatAnswersLittleStaysOffTheFront) {
  const std::vector<ScorePoint> points = {point("a", "good", 0.9, 1000),
                                          point("a", "cheap", 0.3, 10)};
  const Ranking r = rank_cameras(points, {"good", "cheap"});
  ASSERT_EQ(r.cameras.size(), 2u);
  EXPECT_EQ(r.cameras[0].camera, "good");
  EXPECT_EQ(r.cameras[1].fronts, 0u);  // 0.3 < half of 0.9
  RankOptions no_floor;
  no_floor.floor = 0.0;
  EXPECT_EQ(rank_cameras(points, {"good", "cheap"}, no_floor).cameras[1].fronts, 1u);
}

TEST(ScoreRank, FrontsRankFirstThenTheArea) {
  const std::vector<ScorePoint> points = {point("a", "x", 0.95, 100), point("a", "y", 0.90, 200),
                                          point("a", "z", 0.80, 50),  point("b", "x", 0.70, 100),
                                          point("b", "y", 0.90, 100), point("b", "z", 0.60, 100)};
  const Ranking r = rank_cameras(points, {"x", "y", "z"});
  // x: front of a; y: front of b; z: front of a (fastest). Ties on fronts go by the area.
  ASSERT_EQ(r.cameras.size(), 3u);
  for (const CameraRank& c : r.cameras) EXPECT_EQ(c.fronts, 1u) << c.camera;
  EXPECT_GE(r.cameras[0].area, r.cameras[1].area);
  EXPECT_GE(r.cameras[1].area, r.cameras[2].area);
  EXPECT_EQ(r.cameras[0].rank, 1u);
  EXPECT_EQ(r.cameras[2].rank, 3u);
}

TEST(ScoreRank, WithoutTimingOnlyCoverageCounts) {
  // z is fastest everywhere, but untimed the front is the best coverage alone.
  const std::vector<ScorePoint> points = {point("a", "x", 0.95, 100), point("a", "z", 0.80, 1),
                                          point("b", "x", 0.90, 100), point("b", "z", 0.91, 1),
                                          point("c", "x", 0.90, 100), point("c", "z", 0.70, 1)};
  RankOptions untimed;
  untimed.timed = false;
  const Ranking r = rank_cameras(points, {"x", "z"}, untimed);
  ASSERT_EQ(r.cameras.size(), 2u);
  EXPECT_EQ(r.cameras[0].camera, "x");
  EXPECT_EQ(r.cameras[0].fronts, 2u);
  EXPECT_EQ(r.cameras[1].fronts, 1u);
  EXPECT_NEAR(r.cameras[0].area, (0.95 + 0.90 + 0.90) / 3, 1e-12);
  // Timed, z is on every front.
  EXPECT_EQ(rank_cameras(points, {"x", "z"}).cameras[0].camera, "z");
}

TEST(ScoreRank, ACameraWithoutPointsRanksLastAndAPointWithoutTruthIsNotRanked) {
  std::vector<ScorePoint> points = {point("a", "x", 0.9, 100), point("a", "y", 0.8, 100)};
  points.push_back(point("a", "y", 0.0, 1));
  points.back().coverage.reset();  // no truth hits: not on any front, not in the area
  const Ranking r = rank_cameras(points, {"x", "y", "none"});
  ASSERT_EQ(r.cameras.size(), 3u);
  EXPECT_EQ(r.cameras[2].camera, "none");
  EXPECT_EQ(r.cameras[2].scenes, 0u);
  EXPECT_FALSE(r.on_front[2]);
}

TEST(ScoreSuite, FramesArePooledAndTheMedianTimeTaken) {
  const ScorePoint p = score_point_of(R"({
    "metrics": {"coverage": 1.0},
    "capture": {"capture_ms": 2.5},
    "frames": [
      {"covered": 9, "truth_hits": 10, "band_covered": 1, "band_truth_hits": 2,
       "hidden_covered": 0, "hidden_truth_hits": 0, "position_error_all_mean": 0.1,
       "image_psnr_db": 30.0, "ns_per_ray": 900.0},
      {"covered": 1, "truth_hits": 10, "band_covered": 1, "band_truth_hits": 2,
       "hidden_covered": 0, "hidden_truth_hits": 0, "position_error_all_mean": 0.3,
       "image_psnr_db": 20.0, "ns_per_ray": 100.0},
      {"covered": 0, "truth_hits": 0, "band_covered": 0, "band_truth_hits": 0,
       "hidden_covered": 0, "hidden_truth_hits": 0, "position_error_all_mean": null,
       "image_psnr_db": null, "ns_per_ray": 200.0}]})");
  EXPECT_EQ(p.frames, 3u);
  EXPECT_EQ(p.truth_hits, 20u);
  EXPECT_DOUBLE_EQ(*p.coverage, 0.5);  // 10 of 20, not the mean of 0.9, 0.1 and nothing
  EXPECT_DOUBLE_EQ(*p.band_coverage, 0.5);
  EXPECT_FALSE(p.hidden_coverage.has_value());  // nothing hidden: no share
  EXPECT_DOUBLE_EQ(*p.position_error, 0.2);
  EXPECT_DOUBLE_EQ(*p.psnr_db, 25.0);
  EXPECT_DOUBLE_EQ(p.ns_per_ray, 200.0);
  EXPECT_DOUBLE_EQ(p.capture_ms, 2.5);
}

}  // namespace
}  // namespace occam
