// `occam score` end to end on a shrunken suite: a deliberately poor camera (a pinhole placed on
// the far side of the object from the mirror, registered from here) ranks last, and two runs
// from empty caches give the same ranks on coverage.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cameras/pinhole/pinhole.h"
#include "cameras/registry.h"
#include "experiment/score/score.h"
#include "experiment/score/score_report.h"
#include "experiment/score/score_tune.h"
#include "store/store_layout.h"
#include "support/gpu.h"

namespace occam {
namespace {

// The pinhole's placement, then moved through the object's centre to its far side: it sees
// the back of what the mirror reflects.
void place_behind(const ObjectView& view, ParamSet& params) {
  PinholeCamera<double>::fit_to_object(view, params);
  params.set("position", 2.0 * view.sphere.center - view.eye);
}

CameraEntry behind_entry() {
  CameraEntry e = camera_entry<PinholeCamera>();
  e.name = "pinhole_behind";
  e.summary = "a pinhole on the object's far side from the impostor centre (test only)";
  e.fit_to_object = &place_behind;
  return e;
}

class Score : public testing::GpuTest {
 protected:
  void SetUp() override {
    GpuTest::SetUp();
    register_camera(behind_entry());
  }
  void TearDown() override {
    unregister_camera("pinhole_behind");
    GpuTest::TearDown();
  }

  ScoreOptions options(const std::string& folder) {
    ScoreOptions o;
    o.timing.min_batch_ms = 1;  // the ranking, not the timing, is under test
    o.camera = "pinhole_behind";
    // Small enough for CI: 24-pixel eyes, two frames, 64-texel impostors, one method.
    o.sets = {"scene.eye_resolution=24", "scene.eye_path.frames=2", "impostor.resolution=64",
              "intersect.method=curve"};
    o.timed = false;
    o.cache = root_ / folder / "cache";
    o.out = root_ / folder / "out";
    return o;
  }
  ScoreResult score(const std::string& folder) { return run_score(options(folder)); }
  // The suite's occluder scene alone.
  std::filesystem::path one_scene_suite() {
    const std::filesystem::path suite = root_ / "suite";
    std::filesystem::create_directories(suite);
    std::filesystem::copy_file(default_suite_dir() / "VERSION", suite / "VERSION");
    std::filesystem::copy_file(default_suite_dir() / "occluder.toml", suite / "occluder.toml");
    return suite;
  }

  const std::filesystem::path root_ =
      std::filesystem::temp_directory_path() / ("occam_score_" + std::to_string(::getpid()));
};

std::vector<std::string> order(const Ranking& r) {
  std::vector<std::string> names;
  for (const CameraRank& c : r.cameras) names.push_back(c.camera);
  return names;
}

TEST_F(Score, APoorCameraRanksLastAndTwoRunsRankAlike) {
  std::filesystem::remove_all(root_);
  const ScoreResult first = score("first");
  EXPECT_TRUE(first.run.failures.empty()) << first.run.failures.front();
  ASSERT_EQ(first.ranking.cameras.size(), 4u);
  EXPECT_EQ(first.ranking.cameras.back().camera, "pinhole_behind");
  EXPECT_EQ(first.ranking.cameras.back().fronts, 0u);
  // Every scene was scored for every camera, and the poor camera covers less than the pinhole
  // at the same resolution and method on each.
  EXPECT_EQ(first.run.points.size(), first.scenes.size() * 4);
  for (const SuiteScene& s : first.scenes) {
    double poor = -1, pinhole = -1;
    for (const ScorePoint& p : first.run.points) {
      if (p.scene != s.name) continue;
      if (p.camera == "pinhole_behind") poor = p.coverage.value_or(0);
      if (p.camera == "pinhole") pinhole = p.coverage.value_or(0);
    }
    EXPECT_LT(poor, pinhole) << s.name;
  }
  // Timed, it is on no front either: it answers too little to trade for its speed.
  RankOptions timed;
  const Ranking by_time = rank_cameras(first.run.points, first.cameras, timed);
  EXPECT_EQ(by_time.cameras.back().camera, "pinhole_behind");
  EXPECT_EQ(by_time.cameras.back().fronts, 0u);

  const ScoreResult second = score("second");  // a fresh cache: everything computed again
  EXPECT_EQ(second.run.reused, 0u);
  EXPECT_EQ(order(first.ranking), order(second.ranking));
  for (size_t i = 0; i < first.ranking.cameras.size(); ++i)
    EXPECT_EQ(first.ranking.cameras[i].fronts, second.ranking.cameras[i].fronts);

  // A rerun into the same cache computes nothing and writes the score files.
  const ScoreResult again = score("first");
  EXPECT_EQ(again.run.computed, 0u);
  EXPECT_EQ(again.run.reused, first.run.points.size());
  const auto md = write_score(again, root_ / "first" / "out");
  EXPECT_TRUE(std::filesystem::exists(md));
  EXPECT_TRUE(std::filesystem::exists(root_ / "first" / "out" / "score.json"));
  std::filesystem::remove_all(root_);
}

// Tuning computes the scored camera's points at the score's own settings, untimed; the score's
// timed run times them again rather than reading their one-call times back.
TEST_F(Score, TheTimedRunTimesWhatTuningComputed) {
  std::filesystem::remove_all(root_);
  ScoreOptions o = options("tuned");
  o.suite = one_scene_suite();
  o.tune = true;
  const ScoreResult result = run_score(o);
  ASSERT_TRUE(result.run.failures.empty()) << result.run.failures.front();
  EXPECT_EQ(result.run.reused, 0u) << "a point tuning computed was read back as timed";
  size_t tuned = 0;
  for (const ScorePoint& p : result.run.points) {
    if (p.camera != "pinhole_behind") continue;
    ++tuned;
    std::ifstream in(store::point_dir(o.cache / "suite_occluder", p.point) / store::kMetricsFile);
    const nlohmann::json m = nlohmann::json::parse(in);
    EXPECT_EQ(m["timing"]["min_batch_ms"], o.timing.min_batch_ms) << p.point;
    EXPECT_TRUE(m["exact"]["ns_per_ray"].is_number()) << p.point;
    EXPECT_TRUE(m["metrics"]["timed_rays"].get<size_t>() > 0) << p.point;
  }
  EXPECT_EQ(tuned, 1u);
  std::filesystem::remove_all(root_);
}

// `occam score pinhole --tune` searches the pinhole's distance and field of view with as many
// settings as the SPOC's tuning tries, and records what it tried and chose; the score's
// pinhole point is at the chosen setting.
TEST_F(Score, TheTunedPinholeGetsTheBudgetAndItsChoiceIsRecorded) {
  std::filesystem::remove_all(root_);
  ScoreOptions o = options("pinhole");
  o.camera = "pinhole";
  o.suite = one_scene_suite();
  o.tune = true;
  const ScoreResult result = run_score(o);
  ASSERT_TRUE(result.run.failures.empty()) << result.run.failures.front();
  ASSERT_EQ(result.tuning.size(), 1 + kTuneSettings);  // the defaults, then the budget
  EXPECT_EQ(result.tuning.front().set, "");
  double best = result.tuning.front().mean_coverage;
  std::string best_set;
  for (const TriedSetting& t : result.tuning) {
    EXPECT_TRUE(t.set.empty() || t.set.rfind("pinhole.distance_scale=", 0) == 0 ||
                t.set.rfind("pinhole.fov_margin=", 0) == 0)
        << t.set;
    if (t.mean_coverage > best) {
      best = t.mean_coverage;
      best_set = t.set;
    }
  }
  // The last value kept is the best tried, and none is kept when nothing beat the defaults.
  EXPECT_EQ(result.tuned.empty(), best_set.empty());
  if (!result.tuned.empty()) {
    EXPECT_EQ(result.tuned.back(), best_set);
  }
  // Recorded in score.json, and the scored pinhole point carries the chosen keys.
  write_score(result, o.out);
  std::ifstream in(o.out / "score.json");
  const nlohmann::json score = nlohmann::json::parse(in);
  EXPECT_EQ(score["tuned"].get<std::vector<std::string>>(), result.tuned);
  EXPECT_EQ(score["tuning"].size(), result.tuning.size());
  for (const ScorePoint& p : result.run.points) {
    if (p.camera != "pinhole") continue;
    std::ifstream params_in(store::point_dir(o.cache / "suite_occluder", p.point) /
                            store::kParamsFile);
    const std::string params((std::istreambuf_iterator<char>(params_in)),
                             std::istreambuf_iterator<char>());
    for (const std::string& chosen : result.tuned) {
      const std::string key = chosen.substr(0, chosen.find('='));
      EXPECT_NE(params.find("\"" + key + "\""), std::string::npos) << key << " in " << params;
    }
  }
  std::filesystem::remove_all(root_);
}

TEST(CameraRegistry, ARegisteredCameraIsFoundAndRemovedAgain) {
  const size_t before = camera_registry().size();
  register_camera(behind_entry());
  EXPECT_EQ(find_camera("pinhole_behind").name, "pinhole_behind");
  EXPECT_THROW(register_camera(behind_entry()), Error);  // a name twice
  unregister_camera("pinhole_behind");
  EXPECT_EQ(camera_registry().size(), before);
  EXPECT_THROW(find_camera("pinhole_behind"), Error);
  EXPECT_THROW(unregister_camera("pinhole"), Error);  // the listed cameras stay
}

TEST(ScoreTune, SearchesWhatPlacementLeavesAndSetDoesNotFix) {
  // The SPOC's own sizes; not its view frame, image, depth range, field of view or the bounding
  // radius placement fits, nor fx/cx (0 and -1 are switches), nor what --set fixes.
  EXPECT_EQ(tunable_parameters("spoc", {}),
            (std::vector<std::string>{"ramp_start", "ramp_end", "displacement", "falloff_radius"}));
  EXPECT_EQ(tunable_parameters("spoc", {"camera.spoc.displacement=0.3", "spoc.ramp_end=0.5"}),
            (std::vector<std::string>{"ramp_start", "falloff_radius"}));
  // The pinhole's placement keys, which placement reads rather than sets.
  EXPECT_EQ(tunable_parameters("pinhole", {}),
            (std::vector<std::string>{"distance_scale", "fov_margin"}));
  EXPECT_EQ(tunable_parameters("pinhole", {"pinhole.fov_margin=1.2"}),
            (std::vector<std::string>{"distance_scale"}));
}

size_t settings_tried(const std::vector<TuneStep>& steps) {
  size_t n = 0;
  for (const TuneStep& s : steps) n += s.values.size();
  return n;
}

TEST(ScoreTune, EveryCameraGetsTheSameBudget) {
  const std::vector<TuneStep> spoc = tuning_steps("spoc", {});
  const std::vector<TuneStep> pinhole = tuning_steps("pinhole", {});
  EXPECT_EQ(settings_tried(spoc), kTuneSettings);
  EXPECT_EQ(settings_tried(pinhole), kTuneSettings);
  // Four parameters: half and twice each; two: also 2^(+-1/2) each.
  EXPECT_EQ(spoc[2].name, "displacement");
  EXPECT_EQ(spoc[2].values, (std::vector<double>{0.125, 0.5}));
  ASSERT_EQ(pinhole[0].name, "distance_scale");
  ASSERT_EQ(pinhole[0].values.size(), 4u);
  EXPECT_DOUBLE_EQ(pinhole[0].values[0], 0.5);
  EXPECT_DOUBLE_EQ(pinhole[0].values[1], std::sqrt(0.5));
  EXPECT_DOUBLE_EQ(pinhole[0].values[2], std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(pinhole[0].values[3], 2.0);
  // One parameter left: the whole budget on it.
  EXPECT_EQ(settings_tried(tuning_steps("pinhole", {"pinhole.fov_margin=1.2"})), kTuneSettings);
}

}  // namespace
}  // namespace occam
