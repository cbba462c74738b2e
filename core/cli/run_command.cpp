// `occam run <descriptor.toml>` and `occam report <results folder>`.
#include <cstdio>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "experiment/plan/plan.h"
#include "experiment/plan/stage_estimate.h"
#include "experiment/report/report.h"
#include "experiment/run/runner.h"
#include "experiment/spec/descriptor.h"
#include "params/value_parse.h"
#include "store/writer_lock.h"

namespace occam::cli {

void add_timing_option(CLI::App& command, MarginalCostOptions& timing) {
  command
      .add_option("--timing-batch-ms", timing.min_batch_ms,
                  "time each method per ray over batches of at least this many milliseconds "
                  "(docs/metrics.md, time per ray)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10000.0));
}

std::function<int()> add_run_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("run", "Run an experiment descriptor's sweep and write its report");
  auto file = std::make_shared<std::string>();
  auto options = std::make_shared<RunOptions>();
  auto sets = std::make_shared<std::vector<std::string>>();
  auto dry_run = std::make_shared<bool>(false);
  auto shard = std::make_shared<std::string>();
  cmd->add_option("descriptor", *file, "experiment descriptor (.toml)")->required();
  cmd->add_option("--out,--results", options->results_root,
                  "results root folder (--results: the same)")
      ->capture_default_str()
      ->check(output_folder());
  cmd->add_option("--set", *sets,
                  "override a value, section.key=value (repeatable; replaces a swept axis)");
  cmd->add_flag("--dry-run", *dry_run,
                "print the points, the stages that would run and what earlier runs in the results "
                "folder say they cost, and stop");
  cmd->add_flag("--force", options->force, "recompute points that are already finished");
  cmd->add_flag("--fail-fast", options->fail_fast, "stop at the first failed point");
  add_timing_option(*cmd, *options->timing);
  cmd->add_flag("--wait", options->wait,
                "when another occam is writing this experiment, wait for it to finish instead of "
                "refusing (exit 75)");
  cmd->add_option("--shard", *shard,
                  "run only shard I of N (0 <= I < N), as a cluster's array task does; "
                  "`occam merge` then writes the tables");
  return [=]() {
    const Descriptor d = read_descriptor_with_sets(*file, *sets);
    const Plan plan = make_plan(d);  // every error in the descriptor surfaces before any work
    for (const std::string& w : plan.warnings) fmt::print(stderr, "occam: warning: {}\n", w);
    if (!shard->empty()) options->shard = parse_shard(*shard, "--shard");
    if (*dry_run) {
      const Plan listed = options->shard ? shard_plan(plan, *options->shard) : plan;
      fmt::print("{}", describe(listed, d));
      const std::filesystem::path store =
          options->results_root / checked_experiment_name(d.name, SourceLocation{d.file});
      fmt::print("{}", describe_estimates(estimate_stages(listed, store), store));
      if (options->shard) fmt::print("{}", describe_shards(plan, options->shard->count));
      return 0;
    }
    fmt::print("occam run: {} ({} points)\n", d.name, plan.points.size());
    std::fflush(stdout);
    // Held through the report, so that no other writer comes between the tables and it.
    const store::Locks locks = lock_run(d, *options);
    options->held = &locks;
    const RunSummary s = run_experiment(d, plan, *options);
    fmt::print(
        "{} computed, {} already finished, {} failed; stages: {} captures, {} ground truths, {} "
        "intersections\n",
        s.computed, s.skipped, s.failed, s.ran[StageId::kCapture], s.ran[StageId::kGroundTruth],
        s.ran[StageId::kIntersection]);
    if (options->shard) {  // concurrent shards would race on the tables and report
      fmt::print("shard {}: `occam merge {}` writes the tables and report\n",
                 to_string(*options->shard), s.dir.string());
      return s.failed == 0 ? 0 : 5;
    }
    const auto report = write_report(s.dir);
    fmt::print("report: {}\n", report.string());
    return s.failed == 0 ? 0 : 5;
  };
}

std::function<int()> add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "Write report.md and report.html for a results folder");
  auto dir = std::make_shared<std::string>();
  cmd->add_option("folder", *dir, "results/<experiment>")->required();
  auto all = std::make_shared<bool>(false);
  cmd->add_flag("--all", *all,
                "report_all.md and report_all.html: every finished point of the folder, of "
                "whichever plan it was run with");
  return [=]() {
    // A folder that is not there gets no lock file: write_report says there are no results.
    const store::Locks locks =
        std::filesystem::is_directory(*dir)
            ? store::lock_experiment_files(*dir, store::LockWait::kRefuse,
                                           "write the report once it is free")
            : store::Locks{};
    fmt::print("report: {}\n",
               write_report(*dir, *all ? ReportScope::kAll : ReportScope::kPlan).string());
    return 0;
  };
}

}  // namespace occam::cli
