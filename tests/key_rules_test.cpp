// Which stage reads each descriptor key (experiment/plan/key_rules.h): every key has its row, and
// a stage's key changes with the keys it reads and with no other.
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "experiment/plan/key_rules.h"
#include "experiment/plan/plan.h"
#include "experiment/run/runner.h"
#include "experiment/spec/descriptor.h"
#include "experiment/spec/schema.h"
#include "store/store_layout.h"
#include "support/gpu.h"

namespace occam {
namespace {

TEST(KeyRules, EverySchemaKeyHasARowOfItsOwnOrOfItsSection) {
  for (const SchemaSection& s : experiment_schema())
    for (const ParamSpec& spec : s.table.specs()) {
      const std::string key = s.name + "." + spec.name;
      EXPECT_NE(key_rule(key).key, kCameraKeys) << key << " falls to the camera keys' row";
    }
}

TEST(KeyRules, EveryRowNamesASchemaKeyOrSection) {
  for (const KeyRule& rule : key_rules()) {
    const std::string name(rule.key);
    if (rule.key == kCameraKeys || find_section(name)) continue;
    const SchemaSection* section = section_of_key(name);
    ASSERT_NE(section, nullptr) << name;
    EXPECT_NE(section->table.find(name.substr(section->name.size() + 1)), nullptr) << name;
  }
}

// A glass sphere in front of a procedural sphere, its exit and band swept.
constexpr const char* kGlass = R"(
[experiment]
name = "key_rules"
[scene]
object = "procedural:sphere"
rays = "refract"
eye_resolution = 16
[impostor]
camera = "pinhole"
resolution = 32
[metrics]
capture_error = false
truth = "analytic"
[outputs]
images = false
[sweep]
"scene.exit" = ["single", "exact"]
"impostor.resolution" = [32, 64]
)";

const Point& point_with(const Plan& plan, const std::string& exit, int64_t resolution) {
  for (const Point& p : plan.points)
    if (p.text("scene.exit") == exit && p.integer("impostor.resolution") == resolution) return p;
  throw std::runtime_error("no such point");
}

TEST(KeyRules, AStageKeyChangesWithTheKeysItReadsAndNoOther) {
  const Plan plan = make_plan(parse_descriptor(kGlass, "key_rules.toml"));
  ASSERT_EQ(plan.points.size(), 4u);
  const Frame& single = point_with(plan, "single", 32).frames[0];
  const Frame& exact = point_with(plan, "exact", 32).frames[0];
  const Frame& finer = point_with(plan, "single", 64).frames[0];
  // The exit is the refraction's: one scene and one capture for both exits, their own rays.
  EXPECT_EQ(single.key(StageId::kScene), exact.key(StageId::kScene));
  EXPECT_EQ(single.key(StageId::kCapture), exact.key(StageId::kCapture));
  EXPECT_NE(single.key(StageId::kRefraction), exact.key(StageId::kRefraction));
  EXPECT_NE(single.key(StageId::kGroundTruth), exact.key(StageId::kGroundTruth));
  // The resolution is the capture's; a band in bounding radii does not read it.
  EXPECT_EQ(single.key(StageId::kScene), finer.key(StageId::kScene));
  EXPECT_EQ(single.key(StageId::kRefraction), finer.key(StageId::kRefraction));
  EXPECT_EQ(single.key(StageId::kReference), finer.key(StageId::kReference));
  EXPECT_NE(single.key(StageId::kCapture), finer.key(StageId::kCapture));
  EXPECT_EQ(plan.stages[StageId::kScene], 1u);
  EXPECT_EQ(plan.stages[StageId::kCapture], 2u);
  EXPECT_EQ(plan.stages[StageId::kRefraction], 2u);
}

TEST(KeyRules, ABandInTexelsReadsTheImpostorResolution) {
  Descriptor d = parse_descriptor(kGlass, "key_rules.toml");
  d.base["metrics.band_unit"] = {std::string("texels"), {"key_rules.toml"}};
  const Plan plan = make_plan(d);
  EXPECT_NE(point_with(plan, "single", 32).frames[0].key(StageId::kReference),
            point_with(plan, "single", 64).frames[0].key(StageId::kReference));
}

// Keys a stage reads besides its obvious ones: ssr has no impostor, but a hit tolerance in its
// texels reads the resolution; an untraced refraction through a closed-form glass reads
// metrics.truth.
TEST(KeyRules, KeysReadThroughAnotherSettingStayWithTheStageThatReadsThem) {
  Descriptor ssr = parse_descriptor(kGlass, "key_rules.toml");
  ssr.base["intersect.method"] = {std::string("ssr"), {"key_rules.toml"}};
  ssr.base["scene.rays"] = {std::string("reflect"), {"key_rules.toml"}};
  EXPECT_EQ(make_plan(ssr).points.size(), 1u);  // neither the exit nor the resolution applies
  ssr.base["metrics.hit_tolerance_unit"] = {std::string("texels"), {"key_rules.toml"}};
  EXPECT_EQ(make_plan(ssr).points.size(), 2u);
  Descriptor untraced = parse_descriptor(kGlass, "key_rules.toml");
  untraced.base["metrics.ground_truth"] = {false, {"key_rules.toml"}};
  untraced.axes.push_back({{"metrics.truth"},
                           {{{std::string("embree"), {"key_rules.toml"}}},
                            {{std::string("analytic"), {"key_rules.toml"}}}},
                           {"key_rules.toml"}});
  std::set<std::string> rays;
  for (const Point& p : make_plan(untraced).points)
    if (p.text("scene.exit") == "exact" && p.integer("impostor.resolution") == 32)
      rays.insert(p.frames[0].key(StageId::kRefraction));
  EXPECT_EQ(rays.size(), 2u);  // one refraction through the mesh, one through the sphere
}

// Without ground truth a moving object's frames still refract their own rays (the exact exit is
// checked against the object where the frame has it), and the plan counts each run.
constexpr const char* kMovingUntraced = R"(
[experiment]
name = "untraced_motion"
[scene]
object = "procedural:sphere"
rays = "refract"
exit = "exact"
eye_resolution = 16
[scene.motion]
kind = "rigid"
frames = 2
translate = [0.0, 0.3, 0.0]
[impostor]
camera = "pinhole"
resolution = 32
[metrics]
ground_truth = false
capture_error = false
[outputs]
images = false
)";

class UntracedRun : public testing::GpuTest {};

TEST_F(UntracedRun, RunsTheStagesThePlanCounts) {
  const Descriptor d = parse_descriptor(kMovingUntraced, "untraced_motion.toml");
  const Plan plan = make_plan(d);
  ASSERT_EQ(plan.points.size(), 1u);
  EXPECT_EQ(plan.stages[StageId::kRefraction], 2u);  // one a pose
  EXPECT_EQ(plan.stages[StageId::kGroundTruth], 0u);
  RunOptions options;
  options.results_root =
      std::filesystem::temp_directory_path() / ("occam_untraced_" + std::to_string(::getpid()));
  const RunSummary run = run_experiment(d, plan, options);
  ASSERT_EQ(run.failed, 0u);
  EXPECT_EQ(run.ran, plan.stages);
  std::ifstream manifest(run.dir / store::kManifestFile);
  EXPECT_EQ(nlohmann::json::parse(manifest)["stage_runs"]["refraction"], 2);
  std::filesystem::remove_all(options.results_root);
}

}  // namespace
}  // namespace occam
