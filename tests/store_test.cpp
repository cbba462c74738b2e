// The results store's schema (core/store/): a store of another schema version is refused by the
// run, the merge, the status and the report with nothing on disk changed; the tables hold only
// columns of core/store/column_list.h, and columns.json lists each table's header as written.
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiment/plan/plan.h"
#include "experiment/plan/plan_file.h"
#include "experiment/report/report.h"
#include "experiment/run/merge.h"
#include "experiment/run/point_state.h"
#include "experiment/run/result_table.h"
#include "experiment/run/runner.h"
#include "experiment/spec/descriptor.h"
#include "intersect/method.h"
#include "store/columns.h"
#include "store/store_layout.h"
#include "support/scratch_folder.h"
#include "support/text_files.h"
#include "util/error.h"

namespace occam {
namespace {

const std::string kSweep = std::string(OCCAM_TEST_DATA) + "/sweep_stride.toml";

using StoreTest = testing::ScratchFolderTest;

using testing::read_text;
using testing::write_text;

// Every file under `dir` with its content.
std::map<std::string, std::string> snapshot(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[std::filesystem::relative(e.path(), dir).string()] = read_text(e.path());
  return files;
}

// The message of the Error `f` throws; fails the test when it throws none.
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no Error thrown";
  return "";
}

const std::string kForeignManifest = R"({"schema_version": 2, "experiment": "sweep_stride"})";

TEST_F(StoreTest, RunRefusesAStoreOfAnotherSchemaVersionAndWritesNothing) {
  const Descriptor d = read_descriptor(kSweep);
  const Plan plan = make_plan(d);
  RunOptions options;
  options.results_root = root_;
  const std::filesystem::path dir = root_ / d.name;
  write_text(dir / store::kManifestFile, kForeignManifest);
  write_text(dir / store::kPlanFile, "the other schema's plan\n");
  const auto before = snapshot(dir);
  for (const bool force : {false, true}) {
    options.force = force;
    const std::string message = error_of([&] { run_experiment(d, plan, options); });
    EXPECT_NE(message.find((dir / store::kManifestFile).string()), std::string::npos) << message;
    EXPECT_NE(message.find("schema version 2, expected 1"), std::string::npos) << message;
    EXPECT_EQ(snapshot(dir), before) << "force " << force;
  }
}

TEST_F(StoreTest, MergeStatusAndReportRefuseAStoreOfAnotherSchemaVersion) {
  const Plan plan = make_plan(read_descriptor(kSweep));
  write_plan_file(root_, plan);
  write_text(root_ / store::kShardsFolder / "0-of-2.json", R"({"schema_version": 1})");
  write_text(root_ / store::kShardsFolder / "1-of-2.json", R"({"schema_version": 0})");
  write_text(root_ / store::kResultsJsonl, "{\"point\": \"x\", \"status\": \"ok\"}\n");
  const auto before = snapshot(root_);
  const std::string shard = (root_ / store::kShardsFolder / "1-of-2.json").string();
  for (const std::string& message :
       {error_of([&] { merge_results(root_); }), error_of([&] { store_status(root_, plan); }),
        error_of([&] { write_report(root_); })}) {
    EXPECT_NE(message.find(shard + ": results store of schema version 0, expected 1"),
              std::string::npos)
        << message;
  }
  EXPECT_EQ(snapshot(root_), before);
}

// Stores written before manifests carried the field have this layout: version 1.
TEST_F(StoreTest, AManifestWithoutTheFieldIsVersionOneAndAMalformedOneIsNamed) {
  write_text(root_ / store::kManifestFile, R"({"experiment": "sweep_stride"})");
  EXPECT_NO_THROW(store::check_schema_version(root_));
  EXPECT_NO_THROW(store::check_schema_version(root_ / "no_such_store"));
  write_text(root_ / store::kManifestFile, R"({"schema_version": "1"})");
  EXPECT_NE(error_of([&] { store::check_schema_version(root_); }).find("schema version \"1\""),
            std::string::npos);
  write_text(root_ / store::kManifestFile, "{\"schema_version\": ");
  EXPECT_NE(error_of([&] {
              store::check_schema_version(root_);
            }).find((root_ / store::kManifestFile).string() + ": malformed manifest"),
            std::string::npos);
}

// Two points of a plan with the files a run leaves: one finished with two frames, one failed.
Plan two_points(const std::filesystem::path& dir, const nlohmann::json& first_metrics) {
  Plan plan;
  for (const char* id : {"a0", "b1"}) {
    Point p;
    p.id = id;
    p.canonical = nlohmann::json{
        {"impostor.camera", id[0] == 'a' ? "pinhole" : "spoc"},
        {"scene.eye_path.kind",
         "orbit"}}.dump();
    plan.points.push_back(p);
  }
  write_text(store::point_dir(dir, "a0") / store::kMetricsFile, first_metrics.dump());
  write_text(store::point_dir(dir, "b1") / store::kErrorFile, R"({"error": "no, \"quoted\""})");
  return plan;
}

const nlohmann::json kFinished = {
    {"point", "a0"},
    {"code_version", "test"},
    {"metrics", {{"coverage", 0.5}, {"time_ms", 2.0}, {"end_reasons", {{"hit", 3}}}}},
    {"capture", {{"capture_wall_ms", 1.5}, {"triangles_drawn", 12}}},
    {"reference", {{"camera_params", {{"fov_y_deg", 30.0}}}, {"centre", {0, 0, 0}}}},
    {"frames",
     {{{"frame", 0}, {"eye_angle_deg", 0.0}, {"eye_distance_ratio", 1.0}, {"coverage", 0.5}},
      {{"frame", 1}, {"eye_angle_deg", 5.0}, {"eye_distance_ratio", 1.0}, {"capture_ms", 0.0}}}}};

std::vector<std::string> csv_header(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream s(line);
  for (std::string name; std::getline(s, name, ',');) names.push_back(name);
  return names;
}

TEST_F(StoreTest, ColumnsFileListsEachTableHeaderWithUnitAndKind) {
  const Plan plan = two_points(root_, kFinished);
  write_result_tables(root_, plan);
  const nlohmann::json columns = nlohmann::json::parse(read_text(root_ / store::kColumnsFile));
  EXPECT_EQ(columns[store::kSchemaVersionKey], store::kSchemaVersion);
  for (const char* table : {store::kResultsCsv, store::kFramesCsv}) {
    const std::vector<std::string> header = csv_header(root_ / table);
    ASSERT_EQ(columns["tables"][table].size(), header.size()) << table;
    for (size_t i = 0; i < header.size(); ++i) {
      const nlohmann::json& c = columns["tables"][table][i];
      EXPECT_EQ(c["name"], header[i]) << table;
      const std::optional<Column> known = find_column(header[i]);
      ASSERT_TRUE(known) << header[i];
      EXPECT_EQ(c["unit"], known->unit) << header[i];
      EXPECT_EQ(c["kind"], column_kind_name(known->kind)) << header[i];
    }
  }
  // The order store/columns.h gives: record columns around the parameters and values, sorted.
  EXPECT_EQ(csv_header(root_ / store::kResultsCsv),
            (std::vector<std::string>{"point", "status", "param.impostor.camera",
                                      "param.scene.eye_path.kind", "capture.capture_wall_ms",
                                      "capture.triangles_drawn", "metrics.coverage",
                                      "metrics.end_reasons.hit", "metrics.time_ms",
                                      "reference.camera_params.fov_y_deg", "error"}));
  EXPECT_EQ(csv_header(root_ / store::kFramesCsv)[1], column::kMetricsFrame.name);
  // Every named column and family is in the file, with its kind.
  EXPECT_EQ(columns["columns"].size(), std::size(kNamedColumns));
  EXPECT_EQ(columns["columns"][column::kRefractionExactMs.name]["kind"], "timing");
  EXPECT_EQ(columns["families"][kParameterColumns.prefix]["kind"], "parameter");
}

TEST_F(StoreTest, AFieldWithoutAColumnStopsTheTablesBeforeAnyIsWritten) {
  for (const char* where : {"metrics", "frames"}) {
    nlohmann::json metrics = kFinished;
    if (std::string(where) == "metrics")
      metrics["metrics"]["coverage_typo"] = 0.5;
    else
      metrics["frames"][1]["eye_angel_deg"] = 5.0;
    const Plan plan = two_points(root_, metrics);
    const std::string message = error_of([&] { write_result_tables(root_, plan); });
    EXPECT_NE(message.find((store::point_dir(root_, "a0") / store::kMetricsFile).string() +
                           ": field 'metrics." +
                           (std::string(where) == "metrics" ? "coverage_typo" : "eye_angel_deg") +
                           "' is no column"),
              std::string::npos)
        << message;
    EXPECT_FALSE(std::filesystem::exists(root_ / store::kResultsCsv));
    EXPECT_FALSE(std::filesystem::exists(root_ / store::kFramesCsv));
  }
}

// A merge while the first shards still run finds points and no manifest yet: its report says
// what it can rather than stop.
TEST_F(StoreTest, AReportWithoutAManifestNamesTheFolder) {
  const Plan plan = two_points(root_, kFinished);
  write_plan_file(root_, plan);
  merge_results(root_);
  ASSERT_FALSE(std::filesystem::exists(root_ / store::kManifestFile));
  EXPECT_NO_THROW(write_report(root_));
  EXPECT_EQ(read_text(root_ / "report.md").rfind("# " + root_.filename().string() + "\n", 0), 0u);
}

// The cells of `table`'s row `row` (1 the first after the header) by column name; cells hold no
// commas in the rows read here.
std::map<std::string, std::string> csv_row(const std::filesystem::path& table, size_t row) {
  std::ifstream in(table);
  std::string line;
  for (size_t i = 0; i <= row; ++i) std::getline(in, line);
  const std::vector<std::string> names = csv_header(table);
  std::map<std::string, std::string> cells;
  std::stringstream s(line);
  for (size_t c = 0; c < names.size() && std::getline(s, line, ','); ++c) cells[names[c]] = line;
  return cells;
}

// A count is written as an integer however its file holds it, in both tables and both formats,
// and columns.json says which columns are counts; a count that is not whole stops the tables.
TEST_F(StoreTest, CountsAreIntegersInTheTablesAndAFractionalOneIsRefused) {
  nlohmann::json metrics = kFinished;
  metrics["metrics"]["steps_max"] = 89.0;
  metrics["metrics"]["end_reasons"]["hit"] = 3.0;
  metrics["frames"][1]["frame"] = 1.0;
  write_result_tables(root_, two_points(root_, metrics));
  const auto cells = csv_row(root_ / store::kResultsCsv, 1);
  EXPECT_EQ(cells.at("metrics.steps_max"), "89");
  EXPECT_EQ(cells.at("metrics.end_reasons.hit"), "3");
  EXPECT_EQ(cells.at("metrics.time_ms"), "2.0");  // no count: as the file holds it
  EXPECT_EQ(csv_row(root_ / store::kFramesCsv, 2).at("metrics.frame"), "1");
  std::ifstream jsonl(root_ / store::kResultsJsonl);
  std::string first;
  std::getline(jsonl, first);
  EXPECT_TRUE(nlohmann::json::parse(first)["metrics.steps_max"].is_number_integer()) << first;
  const nlohmann::json columns = nlohmann::json::parse(read_text(root_ / store::kColumnsFile));
  EXPECT_EQ(columns["columns"]["metrics.steps_max"].value("count", false), true);
  EXPECT_EQ(columns["columns"]["metrics.coverage"].value("count", false), false);
  for (const nlohmann::json& c : columns["tables"][store::kResultsCsv])
    EXPECT_EQ(c.value("count", false), find_column(c["name"].get<std::string>())->count)
        << c["name"];

  for (const char* table : {store::kResultsCsv, store::kFramesCsv, store::kResultsJsonl})
    std::filesystem::remove(root_ / table);
  metrics["metrics"]["hits"] = 2.5;
  const std::string message =
      error_of([&] { write_result_tables(root_, two_points(root_, metrics)); });
  EXPECT_NE(message.find((store::point_dir(root_, "a0") / store::kMetricsFile).string() +
                         ": field 'metrics.hits' is 2.5; expected a count of rays, a whole number"),
            std::string::npos)
      << message;
  EXPECT_FALSE(std::filesystem::exists(root_ / store::kResultsCsv));
}

// A time depends on the machine: it is left out where a rerun is compared with a run
// (tests/support/same_tables.h, tests/cli/same_results.py), and nothing else is.
TEST(StoreColumns, TheTimingColumnsAreExactlyTheTimes) {
  size_t timings = 0;
  for (const Column& c : kNamedColumns) {
    const std::string unit = c.unit;
    // Times, and what is read off them: a ratio of two times, the batch a slope was fitted over;
    // not what the run asked the timing to be (timing.*), which records how the row was made.
    const bool asked = std::string(c.name).rfind("timing.", 0) == 0;
    const bool timed =
        unit == "ms" || unit == "ns" || unit == "ratio of times" || unit == "rays timed";
    EXPECT_EQ(c.kind == ColumnKind::kTiming, timed && !asked) << c.name;
    if (asked) {
      EXPECT_EQ(c.kind, ColumnKind::kRecord) << c.name;
    }
    timings += c.kind == ColumnKind::kTiming;
  }
  EXPECT_EQ(timings, 23u);
}

TEST(StoreColumns, NamesAreUniqueAndEveryEndReasonHasOne) {
  std::set<std::string> names;
  for (const Column& c : kNamedColumns) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name << " twice";
    for (const ColumnFamily& f : kColumnFamilies)
      EXPECT_NE(std::string(c.name).rfind(f.prefix, 0), 0u) << c.name << " in family " << f.prefix;
  }
  for (int r = 0; r < kEndReasonCount; ++r) {
    const std::string name = "metrics.end_reasons." + std::string(end_reason_name(EndReason(r)));
    const std::optional<Column> c = find_column(name);
    ASSERT_TRUE(c) << name;
    EXPECT_STREQ(c->unit, "rays");
  }
  EXPECT_FALSE(find_column("param."));  // a family's prefix alone names no column
  EXPECT_EQ(find_column(parameter_column("scene.object"))->kind, ColumnKind::kParameter);
  EXPECT_EQ(parameter_key(parameter_column("scene.object")), "scene.object");
}

}  // namespace
}  // namespace occam
