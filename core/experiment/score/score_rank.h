#pragma once
// The score's ranking. Per scene, the error-against-time Pareto front of every point of every
// camera (error = 1 - coverage, time = ns per ray); a camera is on a scene's front when one of
// its points is. A camera scores by how many scenes it is on the front, ties broken by its area
// under the coverage-against-time curve, averaged over scenes. Points that cover less than
// `floor` times the scene's best coverage are kept off the front: answering little fast is no
// trade-off. Without timing (`timed` false) every point costs the same, so the front is the
// best coverage and the area is the best coverage: the ranking on quality alone, which timing
// noise cannot move.
#include <string>
#include <vector>

#include "experiment/score/score_suite.h"

namespace occam {

struct RankOptions {
  bool timed = true;
  double floor = 0.5;
};

struct CameraRank {
  std::string camera;
  size_t rank = 0;  // 1 is best
  size_t fronts = 0;
  std::vector<std::string> front_scenes;
  double area = 0;    // mean over the scored scenes, in [0, 1]
  size_t scenes = 0;  // scenes where it has a point with truth hits
};

struct Ranking {
  std::vector<CameraRank> cameras;  // best first
  std::vector<bool> on_front;       // parallel to the points ranked
};

// Which of (time, error) pairs no other pair beats on both (lower is better; equal pairs are
// both on the front), among those `eligible`.
std::vector<bool> pareto_front(const std::vector<double>& time, const std::vector<double>& error,
                               const std::vector<bool>& eligible);

// The mean, over log time from t_lo to t_hi, of the best coverage among `points` whose time is
// within that budget (0 before the first). With t_hi <= t_lo: the best coverage.
double coverage_time_area(const std::vector<double>& time, const std::vector<double>& coverage,
                          double t_lo, double t_hi);

// `cameras` in the order they rank; every camera named gets a row, with or without points.
Ranking rank_cameras(const std::vector<ScorePoint>& points, const std::vector<std::string>& cameras,
                     const RankOptions& options = {});

}  // namespace occam
