#pragma once
// `occam score CAMERA`: the suite (score_suite.h) run for one camera beside the built-in
// pinhole, SPOC and graph cameras, ranked (score_rank.h) and written as score.md, score.json
// and plots (score_report.h).
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/score/score_rank.h"
#include "experiment/score/score_suite.h"

namespace occam {

// The cameras every score ranks a camera against.
inline const std::vector<std::string> kScoreBaselines = {"pinhole", "spoc", "graph"};

struct ScoreOptions {
  std::string camera;
  std::vector<std::string> sets;  // --set key=value over the suite's values
  bool tune = false;              // search the camera's declared parameters first (score_tune.h)
  bool timed = true;              // false: rank on coverage alone
  // Empty: the run-time data folder's experiments/suite (default_suite_dir), looked up when the
  // score runs, so a data folder without a suite fails `occam score` alone.
  std::filesystem::path suite;
  std::filesystem::path cache = "results/score-cache";
  std::filesystem::path out = "results/score";
  bool force = false;          // recompute cached points
  MarginalCostOptions timing;  // how each point's method is timed per ray
};

// A setting `--tune` tried (score_tune.h): the key=value over those chosen before it (empty: the
// defaults), and the scored camera's mean coverage there (-1 where it was refused).
struct TriedSetting {
  std::string set;
  double mean_coverage = 0;
};

struct ScoreTuning {
  std::vector<std::string> chosen;  // key=value
  std::vector<TriedSetting> tried;  // in the order tried, the defaults first
};

struct ScoreResult {
  std::string camera, suite_version, code_version;
  std::vector<std::string> sets;     // as given, and the tuned ones after them
  std::vector<std::string> tuned;    // what --tune chose, key=value
  std::vector<TriedSetting> tuning;  // what --tune tried
  std::vector<SuiteScene> scenes;
  std::vector<std::string> cameras;  // the one scored first, then the baselines
  SuiteRun run;
  Ranking ranking;
  bool timed = true;
  double floor = 0.5;
};

ScoreResult run_score(const ScoreOptions& options);

}  // namespace occam
