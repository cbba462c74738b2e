#include "experiment/score/score_rank.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace occam {

std::vector<bool> pareto_front(const std::vector<double>& time, const std::vector<double>& error,
                               const std::vector<bool>& eligible) {
  std::vector<bool> front(time.size(), false);
  for (size_t i = 0; i < time.size(); ++i) {
    if (!eligible[i]) continue;
    bool beaten = false;
    for (size_t j = 0; j < time.size() && !beaten; ++j)
      beaten = eligible[j] && time[j] <= time[i] && error[j] <= error[i] &&
               (time[j] < time[i] || error[j] < error[i]);
    front[i] = !beaten;
  }
  return front;
}

double coverage_time_area(const std::vector<double>& time, const std::vector<double>& coverage,
                          double t_lo, double t_hi) {
  if (time.empty()) return 0.0;
  if (!(t_hi > t_lo) || t_lo <= 0) return *std::max_element(coverage.begin(), coverage.end());
  // The best coverage steps up at each point's time: integrate the staircase over log time.
  std::vector<size_t> order(time.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return time[a] < time[b]; });
  const double span = std::log(t_hi) - std::log(t_lo);
  double area = 0, best = 0, at = std::log(t_lo);
  for (size_t i : order) {
    const double step = std::log(std::clamp(time[i], t_lo, t_hi));
    area += best * (step - at);
    at = step;
    best = std::max(best, coverage[i]);
  }
  area += best * (std::log(t_hi) - at);
  return area / span;
}

Ranking rank_cameras(const std::vector<ScorePoint>& points, const std::vector<std::string>& cameras,
                     const RankOptions& options) {
  Ranking ranking;
  ranking.on_front.assign(points.size(), false);
  std::map<std::string, CameraRank> rows;
  for (const std::string& c : cameras) rows[c].camera = c;
  std::map<std::string, std::vector<size_t>> scenes;  // the points with truth hits, by scene
  for (size_t i = 0; i < points.size(); ++i) {
    rows[points[i].camera].camera = points[i].camera;
    if (points[i].coverage) scenes[points[i].scene].push_back(i);
  }
  for (const auto& [scene, indices] : scenes) {
    std::vector<double> time, error;
    std::vector<bool> eligible;
    double best = 0, t_lo = INFINITY, t_hi = 0;
    for (size_t i : indices) best = std::max(best, *points[i].coverage);
    for (size_t i : indices) {
      const double t = options.timed ? std::max(points[i].ns_per_ray, 1e-9) : 1.0;
      time.push_back(t);
      error.push_back(1.0 - *points[i].coverage);
      eligible.push_back(*points[i].coverage >= options.floor * best);
      t_lo = std::min(t_lo, t);
      t_hi = std::max(t_hi, t);
    }
    const std::vector<bool> front = pareto_front(time, error, eligible);
    std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> by_camera;
    std::set<std::string> on_front;
    for (size_t k = 0; k < indices.size(); ++k) {
      const ScorePoint& p = points[indices[k]];
      ranking.on_front[indices[k]] = front[k];
      if (front[k]) on_front.insert(p.camera);
      by_camera[p.camera].first.push_back(time[k]);
      by_camera[p.camera].second.push_back(*p.coverage);
    }
    for (const auto& [camera, curve] : by_camera) {
      CameraRank& row = rows[camera];
      row.area += coverage_time_area(curve.first, curve.second, t_lo, t_hi);
      ++row.scenes;
      if (on_front.count(camera)) {
        ++row.fronts;
        row.front_scenes.push_back(scene);
      }
    }
  }
  for (auto& [camera, row] : rows) {
    // A scene a camera has no point on counts as 0, so missing scenes cannot raise its mean.
    row.area = scenes.empty() ? 0.0 : row.area / double(scenes.size());
    ranking.cameras.push_back(row);
  }
  std::sort(ranking.cameras.begin(), ranking.cameras.end(),
            [](const CameraRank& a, const CameraRank& b) {
              if (a.fronts != b.fronts) return a.fronts > b.fronts;
              if (a.area != b.area) return a.area > b.area;
              return a.camera < b.camera;
            });
  for (size_t i = 0; i < ranking.cameras.size(); ++i) ranking.cameras[i].rank = i + 1;
  return ranking;
}

}  // namespace occam
