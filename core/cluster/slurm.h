#pragma once
// SLURM through its command-line tools: the sbatch script of a submission, `sbatch --parsable`,
// and the one squeue call (and one sacct call per array) that `occam status` makes. Submissions
// are recorded in <results>/slurm/jobs.jsonl, one line per array, never rewritten.
#include <filesystem>
#include <string>
#include <vector>

#include "cluster/job_arrays.h"

namespace occam {

struct SbatchOptions {
  std::string partition, time, mem, gres;  // passed through when set
  int cpus_per_task = 0;                   // 0: the partition's default
  size_t throttle = 0;                     // at most this many tasks at once (%K); 0: no limit
};

struct Submission {
  std::string experiment;
  std::filesystem::path results_dir;     // results/<experiment>
  std::filesystem::path workdir;         // where tasks run, so relative mesh paths still resolve
  std::vector<std::string> run_command;  // occam run ..., to which each task adds --shard I/N
  size_t shards = 1;
  SbatchOptions options;
};

// The script every array of a submission runs; sbatch passes the array's offset as $1.
std::string sbatch_script(const Submission& s);

// MaxArraySize from `scontrol show config`; an Error when scontrol fails.
size_t cluster_max_array_size();

// `sbatch --parsable --array=<spec> <script> <offset>`: the job id, or an Error with sbatch's
// message.
std::vector<std::string> sbatch_command(const std::filesystem::path& script, const JobArray& a);
std::string submit_array(const std::filesystem::path& script, const JobArray& a);

struct ArrayRecord {
  std::string job_id;
  size_t offset = 0, shards = 0;  // task t runs shard offset + t of `shards`
  std::string spec, script;
};
void record_array(const std::filesystem::path& results_dir, const ArrayRecord& r);
std::vector<ArrayRecord> read_array_records(const std::filesystem::path& results_dir);

struct TaskState {
  std::string job_id;  // the array's
  size_t task = 0;
  std::string state;  // RUNNING, PENDING, FAILED, ...
  std::string exit_code;
};

// One squeue call for every array of the experiment: its pending and running tasks. Empty when
// squeue is not installed or fails, as when it cannot reach the controller (`*note` says which,
// and `*failed` is set for the second).
std::vector<TaskState> queued_tasks(const std::string& experiment, std::string* note, bool* failed);

// One sacct call per array: its finished tasks. Empty with `*note` when accounting is off.
std::vector<TaskState> accounted_tasks(const std::vector<ArrayRecord>& arrays, std::string* note);

std::string job_name(const std::string& experiment);  // "occam-<experiment>"

}  // namespace occam
