#include "experiment/run/runner.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <set>

#include <OpenEXR/OpenEXRConfig.h>
#include <assimp/version.h>
#include <fmt/format.h>
#include <unistd.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "experiment/plan/plan_file.h"
#include "experiment/plan/shard.h"
#include "experiment/run/point_compute.h"
#include "experiment/run/point_state.h"
#include "experiment/run/result_table.h"
#include "experiment/run/run_history.h"
#include "experiment/run/stages.h"
#include "io/atomic_file.h"
#include "store/columns.h"
#include "store/store_layout.h"
#include "util/build_info.h"
#include "vk/context.h"

namespace occam {
namespace {

using Clock = std::chrono::steady_clock;

nlohmann::json library_versions() {
  return {{"embree", EmbreeTracer::version()},
          {"openexr", OPENEXR_VERSION_STRING},
          {"assimp",
           fmt::format("{}.{}.{}", aiGetVersionMajor(), aiGetVersionMinor(), aiGetVersionPatch())},
          {"glm", std::to_string(GLM_VERSION)},
          {"fmt", std::to_string(FMT_VERSION)},
          {"nlohmann_json", fmt::format("{}.{}.{}", NLOHMANN_JSON_VERSION_MAJOR,
                                        NLOHMANN_JSON_VERSION_MINOR, NLOHMANN_JSON_VERSION_PATCH)}};
}

// Now in UTC, as ISO 8601 to the second: sorts as it reads.
std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm t{};
  gmtime_r(&now, &t);
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}Z", t.tm_year + 1900, t.tm_mon + 1,
                     t.tm_mday, t.tm_hour, t.tm_min, t.tm_sec);
}

std::filesystem::path experiment_dir(const Descriptor& d, const RunOptions& options) {
  return options.results_root / checked_experiment_name(d.name, SourceLocation{d.file});
}

// The devices the plan's finished points were computed on, from their own records: what a run
// that computed nothing reports.
std::string devices_of(const std::filesystem::path& dir, const Plan& plan) {
  std::set<std::string> devices;
  for (const Point& p : plan.points) {
    std::ifstream in(store::point_dir(dir, p.id) / store::kMetricsFile);
    const nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
    if (m.is_object() && m.contains("provenance") && m["provenance"].contains("vulkan_device"))
      devices.insert(m["provenance"]["vulkan_device"].get<std::string>());
  }
  if (devices.empty()) return "not recorded by the points (computed before they kept it)";
  std::string joined;
  for (const std::string& d : devices) joined += (joined.empty() ? "" : "; ") + d;
  return joined;
}

// The plan as the folder keeps it: what status, merge and a resubmission compare against, and
// the plan's entry in the history (kept when a later run replaces plan.json).
void write_plan_records(const std::filesystem::path& dir, const Descriptor& d, const Plan& whole,
                        const RunOptions& options) {
  // Sibling shards write the same plan, each while it holds the experiment's files.
  const store::Locks files = options.shard
                                 ? store::lock_experiment_files(dir, store::LockWait::kWait, "")
                                 : store::Locks{};
  write_plan_file(dir, whole);
  record_plan(dir, d, whole);
}

// The point computed into its folder `dir`: metrics.json, or error.json where it failed (and
// with fail_fast, the run stops there).
void compute_into(const vk::Context& context, const Point& p, const std::filesystem::path& dir,
                  const MarginalCostOptions* timing, const RunOptions& options, bool terminal,
                  StageCaches& caches, RunSummary& summary) {
  nlohmann::json params = nlohmann::json::parse(p.canonical);
  write_text_atomically(dir / store::kParamsFile, params.dump(2) + "\n");
  try {
    nlohmann::json result = compute_point(context, p, caches, summary.ran, dir, timing);
    if (!p.warnings.empty()) result[column::kWarnings.name] = p.warnings;
    std::error_code ignored;
    std::filesystem::remove(dir / store::kErrorFile, ignored);
    result["provenance"]["finished"] = utc_now();
    write_text_atomically(dir / store::kMetricsFile, result.dump(2) + "\n");
    ++summary.computed;
  } catch (const std::exception& e) {
    ++summary.failed;
    write_text_atomically(dir / store::kErrorFile,
                          nlohmann::json{{"point", p.id}, {"error", e.what()}}.dump(2) + "\n");
    fmt::print(stderr, "{}point {} failed: {}\n", terminal ? "\n" : "", p.id, e.what());
    if (options.fail_fast) throw;
  }
}

// Where the run stands: points done so far, and when the run and the current point started.
struct Progress {
  size_t done;
  Clock::time_point run_start, point_start;
};

// One line per point, with an estimate of the time left: rewritten in place on a terminal.
void print_progress(const Progress& at, const Plan& plan, const Point& p, const RunSummary& summary,
                    bool terminal) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - at.run_start).count();
  const double eta =
      elapsed / double(summary.computed + summary.failed) * double(plan.points.size() - at.done);
  const std::string line =
      fmt::format("[{}/{}] {} {} {} ({:.1f} s, ETA {:.0f} s)", at.done, plan.points.size(), p.id,
                  p.settings.impostor.camera, method_name(p.settings.intersect.method),
                  std::chrono::duration<double>(Clock::now() - at.point_start).count(), eta);
  if (terminal)
    fmt::print("\r{:<100}", line);
  else
    fmt::print("{}\n", line);
  std::fflush(stdout);
}

// How many times the run ran each stage, by the stage's record name.
nlohmann::json stage_runs_json(const StageCounts& ran) {
  nlohmann::json runs = nlohmann::json::object();
  for (const StageDef& stage : stage_table()) runs[std::string(stage.record_name)] = ran[stage.id];
  return runs;
}

// The experiment's manifest: what ran it (descriptor, code, device, machine) and what it ran.
nlohmann::json manifest_json(const Descriptor& d, const RunSummary& summary,
                             const std::string& version, const std::string& device) {
  return {{store::kSchemaVersionKey, store::kSchemaVersion},
          {"experiment", d.name},
          {"descriptor_file", d.file},
          {"descriptor", d.text},
          {"code_version", version},
          {"git_revision", git_revision()},
          {"compiler", compiler_version()},
          {"vulkan_device", device},
          {"libraries", library_versions()},
          {"machine", machine()},
          {"points", summary.points},
          {"computed", summary.computed},
          {"skipped", summary.skipped},
          {"failed", summary.failed},
          {"stage_runs", stage_runs_json(summary.ran)}};
}

}  // namespace

std::string code_version() {
  // The sources' own hash, not a revision: a point is skipped only when the code that would
  // compute it again is exactly the code that did.
  return std::string(OCCAM_VERSION) + "+" + source_stamp().substr(0, 16);
}

store::Locks lock_run(const Descriptor& d, const RunOptions& options) {
  const std::filesystem::path dir = experiment_dir(d, options);
  const store::LockWait wait = options.wait ? store::LockWait::kWait : store::LockWait::kRefuse;
  const std::string hint =
      "pass --wait to start once it is free, or write elsewhere (--results, or another "
      "experiment.name)";
  if (!options.shard) return store::lock_whole_run(dir, wait, hint);
  std::filesystem::path shard_lock = manifest_path(options.shard);
  return store::lock_shard_run(dir, shard_lock.replace_extension(".lock"), wait, hint);
}

RunSummary run_experiment(const Descriptor& d, const Plan& whole, const RunOptions& options) {
  const Plan plan = options.shard ? shard_plan(whole, *options.shard) : whole;
  RunSummary summary;
  summary.points = plan.points.size();
  summary.dir = experiment_dir(d, options);
  store::check_schema_version(summary.dir);  // before anything is written there
  const store::Locks own = options.held ? store::Locks{} : lock_run(d, options);
  std::filesystem::create_directories(summary.dir);
  write_plan_records(summary.dir, d, whole, options);
  const std::string started = utc_now();
  const std::string version = code_version();
  const bool terminal = isatty(STDOUT_FILENO);
  std::unique_ptr<vk::Context> context;
  StageCaches caches;
  const auto start = Clock::now();
  size_t done = 0;
  for (const Point& p : plan.points) {
    ++done;
    const std::filesystem::path dir = store::point_dir(summary.dir, p.id);
    const MarginalCostOptions* timing = options.timing ? &*options.timing : nullptr;
    if (!options.force && point_finished(dir, version, timing)) {
      ++summary.skipped;
    } else {
      if (!context) context = std::make_unique<vk::Context>();
      const auto t0 = Clock::now();
      compute_into(*context, p, dir, timing, options, terminal, caches, summary);
      if (options.print_progress)
        print_progress(Progress{done, start, t0}, plan, p, summary, terminal);
    }
    if (options.progress && !options.progress(done, plan.points.size())) {
      summary.stopped = done < plan.points.size();
      break;
    }
  }
  if (terminal && options.print_progress) fmt::print("\n");

  if (!options.shard) write_result_tables(summary.dir, plan);  // shards leave them to merge
  const std::string device = context ? context->driver_version() : devices_of(summary.dir, plan);
  write_text_atomically(summary.dir / manifest_path(options.shard),
                        manifest_json(d, summary, version, device).dump(2) + "\n");
  record_run(summary.dir, whole,
             {{"started", started},
              {"finished", utc_now()},
              {"descriptor_file", d.file},
              {"code_version", version},
              {"vulkan_device", context ? nlohmann::json(context->driver_version()) : nullptr},
              {"machine", machine()},
              {"shard", options.shard ? nlohmann::json(to_string(*options.shard)) : nullptr},
              {"points", summary.points},
              {"computed", summary.computed},
              {"skipped", summary.skipped},
              {"failed", summary.failed}});
  return summary;
}

}  // namespace occam
