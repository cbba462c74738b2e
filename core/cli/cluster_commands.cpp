// `occam submit`, `occam status` and `occam merge`: a sweep as SLURM job arrays over the store.
// Submission returns at once (nothing has to stay alive); status and merge read the results
// folder, so they work from any node and after any number of resubmissions.
#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cluster/earlier_submissions.h"
#include "cluster/queue_view.h"
#include "cluster/slurm.h"
#include "experiment/plan/plan_file.h"
#include "experiment/plan/shard.h"
#include "experiment/report/report.h"
#include "experiment/run/merge.h"
#include "experiment/run/point_state.h"
#include "io/atomic_file.h"
#include "params/value_parse.h"
#include "store/store_layout.h"
#include "store/writer_lock.h"
#include "util/error.h"

namespace occam::cli {
namespace {

// results/<experiment> however it was typed ("dir/", "./dir").
std::filesystem::path results_folder(const std::string& text) {
  std::filesystem::path dir = std::filesystem::absolute(text).lexically_normal();
  if (dir.filename().empty()) dir = dir.parent_path();
  if (!std::filesystem::is_directory(dir))
    throw Error(SourceLocation{text}, "no such results folder");
  return dir;
}

// A subcommand whose one argument is a results folder.
std::function<int()> add_folder_command(CLI::App& app, const char* name, const char* help,
                                        std::function<int(const std::filesystem::path&)> run) {
  auto* cmd = app.add_subcommand(name, help);
  auto dir_text = std::make_shared<std::string>();
  cmd->add_option("folder", *dir_text, "results/<experiment>")->required();
  return [=]() { return run(results_folder(*dir_text)); };
}

// slurm/submit-<n>.sbatch with the first unused n: an earlier submission's script stays.
std::filesystem::path next_script_path(const std::filesystem::path& dir) {
  for (int n = 1;; ++n) {
    const auto path = dir / "slurm" / fmt::format("submit-{:03}.sbatch", n);
    if (!std::filesystem::exists(path)) return path;
  }
}

void print_ids(const char* what, const std::vector<std::string>& ids) {
  if (ids.empty()) return;
  const size_t shown = std::min<size_t>(ids.size(), 20);
  std::string list;
  for (size_t i = 0; i < shown; ++i) list += " " + ids[i];
  fmt::print("{} ({}):{}{}\n", what, ids.size(), list, shown < ids.size() ? " ..." : "");
}

// `occam status`: the store's view of every point, and the scheduler's of the tasks.
int print_status(const std::filesystem::path& dir) {
  store::check_schema_version(dir);  // before its plan.json, which another schema may spell apart
  const Plan plan = read_plan_file(dir);
  const std::vector<PointStatus> status = store_status(dir, plan);
  const std::vector<ArrayRecord> arrays = read_array_records(dir);

  const QueueView queue = queue_view(dir, plan, arrays);
  std::map<std::string, const ArrayRecord*> by_id;
  for (const ArrayRecord& a : arrays) by_id[a.job_id] = &a;

  std::vector<std::string> finished, failed, in_run, in_queue, started, missing;
  for (size_t i = 0; i < status.size(); ++i) {
    const std::string& id = plan.points[i].id;
    switch (status[i].state) {
      case PointState::kFinished:
        finished.push_back(id);
        break;
      case PointState::kFailed:
        failed.push_back(id + ": " + status[i].error);
        break;
      default:
        if (queue.running[i])
          in_run.push_back(id);
        else if (queue.queued[i])
          in_queue.push_back(id);
        else
          (status[i].state == PointState::kStarted ? started : missing).push_back(id);
    }
  }
  fmt::print(
      "{}: {} points: {} finished, {} failed, {} running, {} queued, {} started without a "
      "running task (killed?), {} missing\n",
      dir.string(), plan.points.size(), finished.size(), failed.size(), in_run.size(),
      in_queue.size(), started.size(), missing.size());
  for (const std::string& f : failed) fmt::print("failed {}\n", f);
  print_ids("running", in_run);
  print_ids("started, no task running", started);
  print_ids("missing", missing);
  if (!queue.note.empty()) fmt::print("({})\n", queue.note);
  if (!arrays.empty()) {
    std::string accounting_note;
    for (const TaskState& t : accounted_tasks(arrays, &accounting_note))
      if (t.state != "COMPLETED" && t.state != "RUNNING" && t.state != "PENDING")
        fmt::print("task {}_{} (shard {}): {}, exit {}\n", t.job_id, t.task,
                   by_id.count(t.job_id) ? by_id[t.job_id]->offset + t.task : t.task, t.state,
                   t.exit_code);
    if (!accounting_note.empty()) fmt::print("({})\n", accounting_note);
  }
  if (!started.empty() || !missing.empty() || !failed.empty())
    fmt::print("to compute what is left: occam submit <descriptor> --slurm (the same flags)\n");
  if (queue.squeue_failed) {
    // The counts above hold no running or queued task: a status that says so is no status.
    std::fflush(stdout);
    fmt::print(stderr, "occam status: {}; running and queued tasks are unknown\n", queue.note);
    return 1;
  }
  return 0;
}

}  // namespace

Descriptor read_descriptor_with_sets(const std::string& file,
                                     const std::vector<std::string>& sets) {
  Descriptor d = read_descriptor(file);
  for (const auto& [key, value] : parse_assignments(sets, "--set", canonical_key))
    apply_override(d, key, value, SourceLocation{"--set " + key});
  return d;
}

namespace {

struct SubmitFlags {
  std::string file, results_root = "results";
  std::vector<std::string> sets;
  bool slurm = false, dry_run = false, replace = false;
  size_t shards = 0;
  SbatchOptions sbatch;
};

void add_submit_flags(CLI::App& cmd, SubmitFlags& f) {
  cmd.add_option("descriptor", f.file, "experiment descriptor (.toml)")->required();
  cmd.add_flag("--slurm", f.slurm, "submit to SLURM (the scheduler occam knows)")->required();
  cmd.add_option("--results", f.results_root, "results root folder")
      ->capture_default_str()
      ->check(output_folder());
  cmd.add_option("--set", f.sets, "override a value, section.key=value (as for run)");
  cmd.add_option("--shards", f.shards,
                 "array tasks in all (default: one per capture, so no capture runs twice)")
      ->check(CLI::PositiveNumber);
  cmd.add_flag("--dry-run", f.dry_run, "print the script and the sbatch commands, submit nothing");
  cmd.add_flag("--replace", f.replace,
               "cancel the tasks of earlier submissions still queued or running (without it, "
               "they refuse the submission)");
  cmd.add_option("--partition", f.sbatch.partition, "sbatch --partition");
  cmd.add_option("--time", f.sbatch.time, "sbatch --time, per task");
  cmd.add_option("--mem", f.sbatch.mem, "sbatch --mem, per task");
  cmd.add_option("--cpus-per-task", f.sbatch.cpus_per_task, "sbatch --cpus-per-task")
      ->check(CLI::PositiveNumber);
  cmd.add_option("--gres", f.sbatch.gres, "sbatch --gres, e.g. gpu:1");
  cmd.add_option("--throttle", f.sbatch.throttle, "at most K tasks of an array at once (%K)")
      ->check(CLI::PositiveNumber);
}

Submission submission_of(const SubmitFlags& f, const Descriptor& d, const Plan& plan) {
  const std::filesystem::path root = std::filesystem::absolute(f.results_root);
  Submission s;
  s.experiment = d.name;
  s.results_dir = root / d.name;
  s.workdir = std::filesystem::current_path();
  s.shards = f.shards ? f.shards : std::max<size_t>(1, capture_group_count(plan));
  s.options = f.sbatch;
  s.run_command = {std::filesystem::read_symlink("/proc/self/exe").string(), "run",
                   std::filesystem::absolute(f.file).string(), "--results", root.string()};
  for (const std::string& set : f.sets) s.run_command.insert(s.run_command.end(), {"--set", set});
  return s;
}

// The shards holding a point that is not finished; a task skips its finished points by hash.
std::set<size_t> pending_shards(const Submission& s, const Plan& plan, const std::string& name) {
  const std::vector<PointStatus> status = store_status(s.results_dir, plan);
  const std::vector<size_t> shard_of = assign_shards(plan, s.shards);
  std::set<size_t> pending;
  size_t unfinished = 0;
  for (size_t i = 0; i < status.size(); ++i)
    if (status[i].state != PointState::kFinished) {
      pending.insert(shard_of[i]);
      ++unfinished;
    }
  fmt::print("occam submit: {} ({} points, {} unfinished)\n{}", name, plan.points.size(),
             unfinished, describe_shards(plan, s.shards));
  return pending;
}

size_t max_array_size_for(bool dry_run) {
  try {
    return cluster_max_array_size();
  } catch (const Error& e) {
    if (!dry_run) throw;
    const size_t slurm_default = 1001;
    fmt::print("({}; assuming MaxArraySize = {})\n", e.what(), slurm_default);
    return slurm_default;
  }
}

void print_submission(const std::filesystem::path& script_path, const std::string& script,
                      const std::vector<JobArray>& arrays) {
  fmt::print("{}:\n{}", script_path.string(), script);
  for (const JobArray& a : arrays) {
    std::string line;
    for (const std::string& arg : sbatch_command(script_path, a)) line += arg + " ";
    fmt::print("{}\n", line);
  }
}

int submit(const SubmitFlags& f) {
  const Descriptor d = read_descriptor_with_sets(f.file, f.sets);
  const Plan plan = make_plan(d);  // every error in the descriptor surfaces before any work
  const Submission s = submission_of(f, d, plan);
  // One submitter at a time, and none beside a whole run (store/writer_lock.h).
  const store::Locks locks =
      f.dry_run ? store::Locks{}
                : store::lock_experiment_files(s.results_dir, store::LockWait::kRefuse,
                                               "submit again once it is free");
  const std::set<size_t> pending = pending_shards(s, plan, d.name);
  if (pending.empty()) {
    fmt::print("nothing to submit: every point is finished\n");
    return 0;
  }
  const std::vector<ArrayRecord> earlier = read_array_records(s.results_dir);
  if (f.dry_run) {
    const EarlierTasks queued = earlier_tasks(d.name, earlier);
    if (!queued.tasks.empty())
      fmt::print(
          "(tasks of an earlier submission are queued or running, {}: a submission "
          "would be refused without --replace)\n",
          describe_tasks(queued.tasks));
  } else {
    replace_or_refuse(s.results_dir, d.name, earlier, f.replace);
  }
  const size_t max_array_size = max_array_size_for(f.dry_run);
  const std::vector<JobArray> arrays =
      split_into_arrays({pending.begin(), pending.end()}, max_array_size, s.options.throttle);
  fmt::print("{} of {} shards to run, in {} array(s) (MaxArraySize {})\n", pending.size(), s.shards,
             arrays.size(), max_array_size);
  const std::string script = sbatch_script(s);
  const std::filesystem::path script_path = next_script_path(s.results_dir);
  if (f.dry_run) {
    print_submission(script_path, script, arrays);
    return 0;
  }
  write_plan_file(s.results_dir, plan);  // status and merge read it before any task starts
  write_text_atomically(script_path, script);
  for (const JobArray& a : arrays) {
    const std::string id = submit_array(script_path, a);
    record_array(s.results_dir, {id, a.offset, s.shards, a.spec, script_path.string()});
    fmt::print("submitted job array {} (--array={}, shards {} to {})\n", id, a.spec,
               a.shards.front(), a.shards.back());
  }
  fmt::print("status: occam status {0}\nwhen done: occam merge {0}\n", s.results_dir.string());
  return 0;
}

}  // namespace

std::function<int()> add_submit_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "submit", "Submit the unfinished points of a sweep as job arrays, print their ids, return");
  auto f = std::make_shared<SubmitFlags>();
  add_submit_flags(*cmd, *f);
  return [f]() { return submit(*f); };
}

std::function<int()> add_status_command(CLI::App& app) {
  return add_folder_command(app, "status",
                            "Finished, failed, running and missing points of a results folder",
                            print_status);
}

std::function<int()> add_merge_command(CLI::App& app) {
  return add_folder_command(
      app, "merge",
      "Rebuild results.csv, results.jsonl, manifest.json and the report from the points",
      [](const std::filesystem::path& dir) {
        const store::Locks locks = store::lock_experiment_files(dir, store::LockWait::kRefuse,
                                                                "merge again once it is free");
        const MergeSummary m = merge_results(dir);
        const Plan plan = read_plan_file(dir);
        const QueueView queue = queue_view(dir, plan, read_array_records(dir));
        std::vector<std::string> running, queued, missing;
        const std::set<std::string> unfinished(m.unfinished.begin(), m.unfinished.end());
        for (size_t i = 0; i < plan.points.size(); ++i)
          if (unfinished.count(plan.points[i].id))
            (queue.running[i]  ? running
             : queue.queued[i] ? queued
                               : missing)
                .push_back(plan.points[i].id);
        fmt::print("merge: {} points: {} finished, {} failed, {} running, {} queued, {} missing\n",
                   m.points, m.finished, m.failed, running.size(), queued.size(), missing.size());
        print_ids("running", running);
        print_ids("queued", queued);
        print_ids("missing", missing);
        if (!queue.note.empty())
          fmt::print("({}; running and queued tasks are counted as missing)\n", queue.note);
        fmt::print("report: {}\n", write_report(dir).string());
        return 0;
      });
}

}  // namespace occam::cli
