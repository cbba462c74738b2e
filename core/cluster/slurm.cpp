#include "cluster/slurm.h"

#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "util/error.h"
#include "util/process.h"

namespace occam {
namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string first_line(const std::string& s) {
  return s.substr(0, s.find('\n'));
}

// "12_3" or "12_[0-3]" split at '_'.
bool split_task_id(const std::string& id, std::string* job, size_t* task) {
  const size_t underscore = id.find('_');
  if (underscore == std::string::npos) return false;
  *job = id.substr(0, underscore);
  std::istringstream rest(id.substr(underscore + 1));
  return bool(rest >> *task) && rest.eof();
}

}  // namespace

std::string job_name(const std::string& experiment) {
  return "occam-" + experiment;
}

std::string sbatch_script(const Submission& s) {
  const SbatchOptions& o = s.options;
  std::string script = fmt::format(
      "#!/bin/bash\n"
      "# occam submit: experiment '{}', one shard of {} per array task.\n"
      "#SBATCH --job-name={}\n"
      "#SBATCH --output={}/%A_%a.log\n"
      "#SBATCH --chdir={}\n",
      s.experiment, s.shards, job_name(s.experiment), (s.results_dir / "slurm").string(),
      s.workdir.string());
  if (!o.partition.empty()) script += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) script += "#SBATCH --time=" + o.time + "\n";
  if (!o.mem.empty()) script += "#SBATCH --mem=" + o.mem + "\n";
  if (o.cpus_per_task > 0) script += fmt::format("#SBATCH --cpus-per-task={}\n", o.cpus_per_task);
  if (!o.gres.empty()) script += "#SBATCH --gres=" + o.gres + "\n";
  script +=
      "# Task ids stay under the cluster's MaxArraySize, so later arrays start at an offset ($1).\n"
      "set -eu\n";
  std::string command = "exec";
  for (const std::string& a : s.run_command) command += " " + shell_quote(a);
  return script + command +
         fmt::format(" --shard \"$(( $1 + SLURM_ARRAY_TASK_ID ))/{}\"\n", s.shards);
}

size_t cluster_max_array_size() {
  const ProcessResult r = run_process({"scontrol", "show", "config"});
  if (!r.started)
    throw Error("scontrol not found: is this a SLURM login node? (--dry-run works without)");
  if (r.status != 0)
    throw Error(fmt::format("scontrol show config failed (exit {}): {}", r.status,
                            first_line(r.err + r.out)));
  return parse_max_array_size(r.out);
}

std::vector<std::string> sbatch_command(const std::filesystem::path& script, const JobArray& a) {
  return {"sbatch", "--parsable", "--array=" + a.spec, script.string(), std::to_string(a.offset)};
}

std::string submit_array(const std::filesystem::path& script, const JobArray& a) {
  const ProcessResult r = run_process(sbatch_command(script, a));
  if (!r.started) throw Error("sbatch not found");
  if (r.status != 0)
    throw Error(fmt::format("sbatch --array={} failed (exit {}): {}", a.spec, r.status,
                            first_line(r.err + r.out)));
  std::string id = first_line(r.out);
  return id.substr(0, id.find(';'));  // "id;cluster" on a federation
}

void record_array(const std::filesystem::path& dir, const ArrayRecord& r) {
  const std::filesystem::path path = dir / "slurm" / "jobs.jsonl";
  std::string text;
  if (std::ifstream in(path); in) text.assign(std::istreambuf_iterator<char>(in), {});
  text += nlohmann::json{{"job_id", r.job_id},
                         {"offset", r.offset},
                         {"shards", r.shards},
                         {"array", r.spec},
                         {"script", r.script}}
              .dump() +
          "\n";
  write_text_atomically(path, text);
}

std::vector<ArrayRecord> read_array_records(const std::filesystem::path& dir) {
  std::vector<ArrayRecord> records;
  std::ifstream in(dir / "slurm" / "jobs.jsonl");
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty()) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(line);
      records.push_back(
          {j.at("job_id"), j.at("offset"), j.at("shards"), j.at("array"), j.at("script")});
    } catch (const nlohmann::json::exception& e) {
      throw Error(SourceLocation{(dir / "slurm" / "jobs.jsonl").string(), number},
                  std::string("malformed record: ") + e.what());
    }
  }
  return records;
}

std::vector<TaskState> queued_tasks(const std::string& experiment, std::string* note,
                                    bool* failed) {
  const ProcessResult r =
      run_process({"squeue", "-h", "-r", "-n", job_name(experiment), "-o", "%i %T"});
  std::vector<TaskState> tasks;
  if (!r.started || r.status != 0) {
    *note = r.started
                ? fmt::format("squeue failed (exit {}): {}", r.status, first_line(r.err + r.out))
                : "squeue not installed";
    *failed = r.started;
    return tasks;
  }
  std::istringstream lines(r.out);
  for (std::string id, state; lines >> id >> state;) {
    TaskState t;
    t.state = state;
    if (split_task_id(id, &t.job_id, &t.task)) tasks.push_back(t);
  }
  return tasks;
}

std::vector<TaskState> accounted_tasks(const std::vector<ArrayRecord>& arrays, std::string* note) {
  std::vector<TaskState> tasks;
  for (const ArrayRecord& a : arrays) {
    const ProcessResult r =
        run_process({"sacct", "-n", "-P", "-X", "-j", a.job_id, "-o", "JobID,State,ExitCode"});
    if (!r.started || r.status != 0) {
      *note = r.started ? "sacct: " + first_line(r.err + r.out) : "sacct not installed";
      return {};
    }
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) {
      std::istringstream fields(line);
      std::string id, state, exit_code;
      std::getline(fields, id, '|');
      std::getline(fields, state, '|');
      std::getline(fields, exit_code, '|');
      TaskState t;
      t.state = state.substr(0, state.find(' '));  // "CANCELLED by 0"
      t.exit_code = exit_code;
      if (split_task_id(id, &t.job_id, &t.task)) tasks.push_back(t);
    }
  }
  return tasks;
}

}  // namespace occam
