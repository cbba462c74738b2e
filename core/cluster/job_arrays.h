#pragma once
// Job arrays within a cluster's MaxArraySize. SLURM refuses a task index at or over MaxArraySize
// ("Invalid job array specification"), so shards are cut into blocks of MaxArraySize: block k
// runs shards [k * M, (k + 1) * M) as task ids 0..M-1 with offset k * M.
#include <string>
#include <vector>

namespace occam {

struct JobArray {
  size_t offset = 0;           // the shard of task id 0
  std::vector<size_t> shards;  // the shards this array runs, ascending
  std::string spec;            // sbatch --array: "0-3,7,9-11" with "%K" when throttled
};

// `shards`: the shard indices to run, ascending and distinct. throttle 0: no limit.
std::vector<JobArray> split_into_arrays(const std::vector<size_t>& shards, size_t max_array_size,
                                        size_t throttle);

// "0-3,7,9-11" for {0, 1, 2, 3, 7, 9, 10, 11}.
std::string compress_ranges(const std::vector<size_t>& ids);

// MaxArraySize from `scontrol show config` output; an Error when absent or zero (arrays
// disabled).
size_t parse_max_array_size(const std::string& scontrol_config);

}  // namespace occam
