#include "experiment/score/score.h"

#include <algorithm>

#include "cameras/registry.h"
#include "experiment/run/runner.h"
#include "experiment/score/score_tune.h"

namespace occam {

ScoreResult run_score(const ScoreOptions& options) {
  find_camera(options.camera, SourceLocation{"occam score"});  // a typo fails before any work
  ScoreResult result;
  result.camera = options.camera;
  result.code_version = code_version();
  result.timed = options.timed;
  const Suite suite = read_suite(options.suite.empty() ? default_suite_dir() : options.suite);
  result.suite_version = suite.version;
  result.scenes = suite.scenes;
  result.cameras = {options.camera};
  for (const std::string& c : kScoreBaselines)
    if (c != options.camera) result.cameras.push_back(c);
  result.sets = options.sets;
  if (options.tune) {
    ScoreTuning tuning = tune_camera(suite, options);
    result.tuned = std::move(tuning.chosen);
    result.tuning = std::move(tuning.tried);
    // The built-in cameras keep the suite's settings: the tuned keys are the camera's own.
    result.sets.insert(result.sets.end(), result.tuned.begin(), result.tuned.end());
  }
  SuiteRunOptions run;
  run.cameras = result.cameras;
  run.sets = result.sets;
  run.cache = options.cache;
  run.force = options.force;
  run.timing = options.timing;
  result.run = run_suite(suite, run);
  RankOptions rank;
  rank.timed = options.timed;
  result.floor = rank.floor;
  result.ranking = rank_cameras(result.run.points, result.cameras, rank);
  return result;
}

}  // namespace occam
