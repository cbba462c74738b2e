#pragma once
// Which points of a results folder a SLURM task holds now: the recorded arrays (slurm/jobs.jsonl)
// against one squeue call, each pending or running task mapped to the shard it runs and so to
// its points. `occam status` and `occam merge` both say so, so that a point a running task will
// write is not reported only as missing.
#include <filesystem>
#include <string>
#include <vector>

#include "cluster/slurm.h"
#include "experiment/plan/plan.h"

namespace occam {

struct QueueView {
  std::vector<bool> running, queued;  // per point of the plan
  // Why the queue could not be read ("squeue failed: ...", "squeue not installed"); "" when it
  // was, or when no array was ever submitted.
  std::string note;
  bool squeue_failed = false;  // squeue ran and failed: running and queued counts are unknown
};

QueueView queue_view(const std::filesystem::path& dir, const Plan& plan,
                     const std::vector<ArrayRecord>& arrays);

}  // namespace occam
