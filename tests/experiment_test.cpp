// The planner and the store: stages run once per key, camera axes apply to their camera only,
// and the run writes what the manifest says.
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "experiment/plan/plan.h"
#include "experiment/run/runner.h"
#include "experiment/spec/descriptor.h"
#include "store/columns.h"
#include "store/store_layout.h"
#include "support/gpu.h"

namespace occam {
namespace {

const std::string kSweep = std::string(OCCAM_TEST_DATA) + "/sweep_stride.toml";

TEST(Descriptor, AKeyInSweepIsNotToldToTrySweep) {
  try {
    check_key("sweep.scene.eye", ParamValue(glm::dvec3(1, 2, 3)), SourceLocation{"--set"});
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("[sweep] holds no keys of its own"), std::string::npos) << m;
    EXPECT_EQ(m.find("did you mean 'sweep'"), std::string::npos) << m;
    EXPECT_EQ(m.find(", sweep"), std::string::npos) << m;
  }
}

TEST(Plan, EightStridesTimesTwoCamerasCaptureTwice) {
  const Descriptor d = read_descriptor(kSweep);
  const Plan plan = make_plan(d);
  EXPECT_EQ(plan.points.size(), 16u);
  EXPECT_EQ(plan.stages[StageId::kCapture], 2u);
  EXPECT_EQ(plan.stages[StageId::kScene], 1u);
  EXPECT_EQ(plan.stages[StageId::kGroundTruth], 1u);
  EXPECT_EQ(plan.stages[StageId::kRefraction], 0u);  // reflected rays: no refraction stage
  size_t with_spoc_keys = 0;
  for (const Point& p : plan.points) {
    const bool spoc = p.text("impostor.camera") == "spoc";
    EXPECT_EQ(p.params.count("spoc.displacement"), spoc ? 1u : 0u)
        << "a pinhole point carries a SPOC parameter";
    with_spoc_keys += spoc;
  }
  EXPECT_EQ(with_spoc_keys, 8u);
}

TEST(Plan, CameraAxesDoNotMultiplyOtherCameras) {
  Descriptor d = read_descriptor(kSweep);
  SweepAxis axis;
  axis.keys = {"spoc.ramp_end"};
  for (double v : {-0.25, 0.0, 0.5}) axis.values.push_back({{v, {"test"}}});
  d.axes.push_back(axis);
  const Plan plan = make_plan(d);
  EXPECT_EQ(plan.points.size(), 8u + 8u * 3u);  // pinhole x 8 strides, spoc x 8 strides x 3 ramps
  EXPECT_EQ(plan.stages[StageId::kCapture], 1u + 3u);
}

TEST(Plan, RefractedRaysRunTheRefractionStage) {
  Descriptor d = read_descriptor(kSweep);
  apply_override(d, "scene.rays", std::string("refract"), {"--set scene.rays"});
  EXPECT_EQ(make_plan(d).stages[StageId::kRefraction], 1u);
}

TEST(Plan, PointIdsDependOnParametersNotOrder) {
  const Plan a = make_plan(read_descriptor(kSweep));
  Descriptor d = read_descriptor(kSweep);
  std::reverse(d.axes.begin(), d.axes.end());
  const Plan b = make_plan(d);
  std::set<std::string> ids_a, ids_b;
  for (const Point& p : a.points) ids_a.insert(p.id);
  for (const Point& p : b.points) ids_b.insert(p.id);
  EXPECT_EQ(ids_a, ids_b);
}

// scene.import_memory only lets a large mesh through its import: it is in a point's settings but
// not in its id nor its scene's, so raising it leaves every result where it was.
TEST(Plan, TheImportMemoryKeyChangesNoId) {
  const Plan a = make_plan(read_descriptor(kSweep));
  Descriptor d = read_descriptor(kSweep);
  apply_override(d, "scene.import_memory", int64_t(8192), {"--set scene.import_memory"});
  const Plan b = make_plan(d);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].id, b.points[i].id);
    EXPECT_EQ(a.points[i].scene_key, b.points[i].scene_key);
    EXPECT_EQ(b.points[i].settings.scene.import_memory, 8192);
  }
}

const std::string kZip = std::string(OCCAM_TEST_DATA) + "/zip_sweep.toml";

TEST(Plan, SetOnAZippedKeyHoldsForEveryPointAndTheGroupGoesOn) {
  Descriptor d = read_descriptor(kZip);
  ASSERT_EQ(make_plan(d).points.size(), 6u);
  apply_override(d, "impostor.resolution", int64_t(96), {"--set impostor.resolution"});
  const Plan plan = make_plan(d);
  ASSERT_EQ(plan.points.size(), 6u);  // 2 cameras x 3 strides: the group still varies the stride
  std::set<double> strides;
  for (const Point& p : plan.points) {
    EXPECT_EQ(p.integer("impostor.resolution"), 96);
    strides.insert(p.number("intersect.stride_px"));
  }
  EXPECT_EQ(strides, (std::set<double>{0.5, 1.0, 2.0}));
  apply_override(d, "intersect.stride_px", 1.5, {"--set intersect.stride_px"});
  // The group goes on in the key still free, the SPOC's pole (two distinct of its three), which
  // the pinhole does not read: one pinhole point and two SPOC points.
  const Plan pole_only = make_plan(d);
  EXPECT_EQ(pole_only.points.size(), 3u);
  for (const Point& p : pole_only.points) EXPECT_EQ(p.number("intersect.stride_px"), 1.5);
}

TEST(Plan, AKeySweptTwiceIsAnErrorAtTheSecondAxis) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("occam_twice_" + std::to_string(::getpid()) + ".toml");
  std::ifstream in(kZip);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.insert(text.find("[[sweep.zip]]"), "\"intersect.stride_px\" = [4.0]\n\n");
  std::ofstream(path) << text;
  try {
    read_descriptor(path.string());
    ADD_FAILURE() << "a key swept as a plain axis and in a zip was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sweep key 'intersect.stride_px' is also swept"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

TEST(Plan, ACameraAxisNoPointUsesIsAnError) {
  Descriptor d = read_descriptor(kSweep);
  apply_override(d, "impostor.camera", std::string("pinhole"), {"--set impostor.camera"});
  try {
    make_plan(d);  // the spoc.displacement axis now varies nothing
    ADD_FAILURE() << "a sweep over a SPOC key with no SPOC point was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sweep_stride.toml:21"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no point uses that camera"), std::string::npos)
        << e.what();
  }
}

TEST(Plan, ASweepOverTheLimitIsRefusedBeforeAnyPointIsBuilt) {
  Descriptor d = read_descriptor(kSweep);
  for (const char* key : {"intersect.max_steps", "intersect.refine_steps"}) {
    SweepAxis axis;
    axis.keys = {key};
    axis.where = {"test", 1};
    for (int64_t v = 1; v <= 60; ++v) axis.values.push_back({{v, {"test"}}});
    d.axes.push_back(axis);
  }
  // 2 x 8 x 1 x 60 x 60 = 57600 points would plan; one more axis of 2 makes 115200.
  SweepAxis seeds;
  seeds.keys = {"metrics.band_width"};
  seeds.where = {"test", 2};
  seeds.values = {{{0.01, {"test"}}}, {{0.02, {"test"}}}};
  d.axes.push_back(seeds);
  try {
    make_plan(d);
    ADD_FAILURE() << "a plan of 115200 points was built";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("115200 points, over the limit of 100000"), std::string::npos) << what;
    EXPECT_NE(what.find("intersect.max_steps (60 values)"), std::string::npos) << what;
  }
}

TEST(Descriptor, ExperimentNamesStayInsideTheResultsRoot) {
  for (const std::string& bad :
       std::vector<std::string>{"../sibling", "", ".", "..", "/abs/path", "a/b", "a\\b",
                                std::string(200, 'x'), "tab\there"}) {
    Descriptor d = read_descriptor(kSweep);
    EXPECT_THROW(apply_override(d, "experiment.name", bad, {"--set experiment.name"}), Error)
        << "accepted '" << bad << "'";
    EXPECT_EQ(d.name, "sweep_stride");
  }
  Descriptor d = read_descriptor(kSweep);
  apply_override(d, "experiment.name", std::string("sweep.v2-b_3"), {"--set experiment.name"});
  EXPECT_EQ(d.name, "sweep.v2-b_3");
}

class Experiment : public testing::GpuTest {};

TEST_F(Experiment, RunWritesTheStoreAndCountsStages) {
  const Descriptor d = read_descriptor(kSweep);
  const Plan plan = make_plan(d);
  RunOptions options;
  options.results_root =
      std::filesystem::temp_directory_path() / ("occam_exp_" + std::to_string(::getpid()));
  const RunSummary first = run_experiment(d, plan, options);
  EXPECT_EQ(first.computed, 16u);
  EXPECT_EQ(first.failed, 0u);
  EXPECT_EQ(first.ran[StageId::kCapture], 2u);
  EXPECT_EQ(first.ran[StageId::kGroundTruth], 1u);
  EXPECT_EQ(first.ran[StageId::kRefraction], 0u);
  std::ifstream manifest(first.dir / store::kManifestFile);
  const nlohmann::json m = nlohmann::json::parse(manifest);
  EXPECT_EQ(m["stage_runs"]["capture"], 2);
  EXPECT_FALSE(m["git_revision"].get<std::string>().empty());
  for (const Point& p : plan.points) {
    EXPECT_TRUE(std::filesystem::exists(store::point_dir(first.dir, p.id) / store::kParamsFile));
    EXPECT_TRUE(std::filesystem::exists(store::point_dir(first.dir, p.id) / store::kMetricsFile));
  }
  EXPECT_EQ(m[store::kSchemaVersionKey], store::kSchemaVersion);
  std::ifstream csv(first.dir / store::kResultsCsv);
  std::string header;
  std::getline(csv, header);
  const size_t lines = 1 + size_t(std::count(std::istreambuf_iterator<char>(csv), {}, '\n'));
  EXPECT_EQ(lines, 1u + 16u);
  // columns.json lists the header as written, each column with the kind the schema gives it.
  std::ifstream columns_file(first.dir / store::kColumnsFile);
  const nlohmann::json columns = nlohmann::json::parse(columns_file);
  std::string listed;
  for (const nlohmann::json& c : columns["tables"][store::kResultsCsv]) {
    listed += (listed.empty() ? "" : ",") + c["name"].get<std::string>();
    EXPECT_EQ(c["kind"], column_kind_name(find_column(c["name"].get<std::string>())->kind));
  }
  EXPECT_EQ(listed, header);
  // A rerun finds everything finished and computes nothing.
  const RunSummary second = run_experiment(d, plan, options);
  EXPECT_EQ(second.computed, 0u);
  EXPECT_EQ(second.skipped, 16u);
  EXPECT_EQ(second.ran[StageId::kCapture], 0u);
  std::filesystem::remove_all(options.results_root);
}

// Each reflector shape's default eye sees the object in it; an eye that sees nothing is warned
// about at plan time, and its point records counts of 0 and no made-up shares or PSNR.
TEST_F(Experiment, EveryReflectorShapeSeesTheObjectAndABlindEyeIsNamed) {
  Descriptor d = read_descriptor(kSweep);
  apply_override(d, "impostor.camera", std::string("pinhole"), {"--set impostor.camera"});
  d.axes.erase(std::remove_if(d.axes.begin(), d.axes.end(),
                              [](const SweepAxis& a) { return a.keys[0] != "impostor.camera"; }),
               d.axes.end());
  SweepAxis shapes;
  shapes.keys = {"scene.reflector"};
  shapes.where = {"test", 1};
  for (const char* s : {"sphere", "plane", "torus"})
    shapes.values.push_back({{std::string(s), {"test"}}});
  d.axes.push_back(shapes);
  RunOptions options;
  options.results_root =
      std::filesystem::temp_directory_path() / ("occam_shapes_" + std::to_string(::getpid()));
  const Plan seeing = make_plan(d);
  ASSERT_EQ(seeing.points.size(), 3u);
  EXPECT_TRUE(seeing.warnings.empty()) << seeing.warnings.front();
  const RunSummary run = run_experiment(d, seeing, options);
  ASSERT_EQ(run.failed, 0u);
  for (const Point& p : seeing.points) {
    std::ifstream in(store::point_dir(run.dir, p.id) / store::kMetricsFile);
    const nlohmann::json m = nlohmann::json::parse(in)["metrics"];
    EXPECT_GT(m["truth_hits"].get<size_t>(), 20u) << p.text("scene.reflector");
    EXPECT_TRUE(m["coverage"].is_number()) << p.text("scene.reflector");
  }

  apply_override(d, "scene.reflector", std::string("plane"), {"--set scene.reflector"});
  apply_override(d, "scene.eye", glm::dvec3(0.8, 1.5, 2.0), {"--set scene.eye"});
  const Plan blind = make_plan(d);
  ASSERT_EQ(blind.warnings.size(), 1u);
  EXPECT_NE(blind.warnings[0].find("--set scene.reflector: the plane reflector"), std::string::npos)
      << blind.warnings[0];
  const RunSummary blind_run = run_experiment(d, blind, options);
  std::ifstream in(store::point_dir(blind_run.dir, blind.points[0].id) / store::kMetricsFile);
  const nlohmann::json m = nlohmann::json::parse(in)["metrics"];
  EXPECT_EQ(m["truth_hits"], 0);
  EXPECT_EQ(m["band_truth_hits"], 0);
  EXPECT_TRUE(m["coverage"].is_null());
  EXPECT_TRUE(m["image_psnr_db"].is_null());
  std::filesystem::remove_all(options.results_root);
}

// One results table, one set of rays: every camera and method of a scene shares the reference's
// band and hidden set, so their shares have the same denominators; a hit counts as covered only
// near the truth, so the environment map's coverage is below its hit rate.
TEST_F(Experiment, EveryCameraOfASceneHasTheSameDenominators) {
  const Descriptor d = read_descriptor(std::string(OCCAM_TEST_DATA) + "/same_reference.toml");
  const Plan plan = make_plan(d);
  ASSERT_EQ(plan.points.size(), 5u);
  EXPECT_EQ(plan.stages[StageId::kReference], 1u);
  RunOptions options;
  options.results_root =
      std::filesystem::temp_directory_path() / ("occam_same_ref_" + std::to_string(::getpid()));
  const RunSummary run = run_experiment(d, plan, options);
  ASSERT_EQ(run.failed, 0u);
  EXPECT_EQ(run.ran[StageId::kReference], 1u);
  std::vector<nlohmann::json> metrics, references;
  for (const Point& p : plan.points) {
    std::ifstream in(store::point_dir(run.dir, p.id) / store::kMetricsFile);
    const nlohmann::json j = nlohmann::json::parse(in);
    metrics.push_back(j["metrics"]);
    references.push_back(j["reference"]);
  }
  EXPECT_GT(metrics[0]["band_truth_hits"].get<size_t>(), 0u);
  EXPECT_GT(metrics[0]["hidden_truth_hits"].get<size_t>(), 0u);  // the front sphere hides some
  for (size_t i = 0; i < metrics.size(); ++i) {
    const std::string what =
        plan.points[i].text("impostor.camera") + "/" + plan.points[i].text("intersect.method");
    for (const char* key :
         {"rays", "truth_hits", "truth_misses", "band_truth_hits", "hidden_truth_hits"})
      EXPECT_EQ(metrics[i][key], metrics[0][key]) << key << " of " << what;
    EXPECT_EQ(references[i], references[0]) << what;
    const auto count = [&](const char* key) { return metrics[i][key].get<size_t>(); };
    EXPECT_LE(count("covered"), count("both_hit")) << what;
    // Each truth hit is covered, a wrong surface or missed; the rates are over the scene's rays.
    EXPECT_EQ(
        count("covered") + count("wrong_surfaces") + (count("truth_hits") - count("both_hit")),
        count("truth_hits"))
        << what;
    EXPECT_EQ(metrics[i]["false_hit_rate"],
              double(count("false_hits")) / double(count("truth_misses")))
        << what;
    EXPECT_EQ(metrics[i]["wrong_surface_rate"],
              double(count("wrong_surfaces")) / double(count("truth_hits")))
        << what;
  }
  // The pulled-back pinhole's impostor moved (it answers otherwise) while its reference did not.
  std::vector<double> pinhole_coverage;
  for (size_t i = 0; i < plan.points.size(); ++i)
    if (plan.points[i].text("impostor.camera") == "pinhole" &&
        plan.points[i].text("intersect.method") == "curve")
      pinhole_coverage.push_back(metrics[i]["coverage"].get<double>());
  ASSERT_EQ(pinhole_coverage.size(), 2u);
  EXPECT_NE(pinhole_coverage[0], pinhole_coverage[1]);
  const nlohmann::json& envmap = metrics[0];
  ASSERT_EQ(plan.points[0].text("intersect.method"), "envmap");
  EXPECT_LT(envmap["coverage"].get<double>(), 0.5 * envmap["hit_rate"].get<double>());
  std::filesystem::remove_all(options.results_root);
}

}  // namespace
}  // namespace occam
