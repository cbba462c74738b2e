// Job arrays under MaxArraySize: task ids never reach it, every shard runs once, and a
// resubmission's sparse shards keep their offsets.
#include <gtest/gtest.h>

#include "cluster/job_arrays.h"
#include "cluster/slurm.h"
#include "util/error.h"

namespace occam {
namespace {

std::vector<size_t> iota(size_t n) {
  std::vector<size_t> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

TEST(JobArrays, CompressesRanges) {
  EXPECT_EQ(compress_ranges({0, 1, 2, 3, 7, 9, 10, 11}), "0-3,7,9-11");
  EXPECT_EQ(compress_ranges({5}), "5");
  EXPECT_EQ(compress_ranges({}), "");
}

TEST(JobArrays, FitsInOneArrayUnderTheLimit) {
  const auto arrays = split_into_arrays(iota(2), 2, 0);
  ASSERT_EQ(arrays.size(), 1u);
  EXPECT_EQ(arrays[0].offset, 0u);
  EXPECT_EQ(arrays[0].spec, "0-1");
}

TEST(JobArrays, SplitsAtMaxArraySizeWithOffsets) {
  const auto arrays = split_into_arrays(iota(5), 2, 0);
  ASSERT_EQ(arrays.size(), 3u);
  EXPECT_EQ(arrays[0].spec, "0-1");
  EXPECT_EQ(arrays[1].offset, 2u);
  EXPECT_EQ(arrays[1].spec, "0-1");
  EXPECT_EQ(arrays[2].offset, 4u);
  EXPECT_EQ(arrays[2].spec, "0");
  size_t shards = 0;
  for (const JobArray& a : arrays) {
    shards += a.shards.size();
    for (size_t s : a.shards) EXPECT_LT(s - a.offset, 2u) << "task id at or over MaxArraySize";
  }
  EXPECT_EQ(shards, 5u);
}

TEST(JobArrays, ResubmitsSparseShardsWithThrottle) {
  const auto arrays = split_into_arrays({1, 2, 3, 1500, 2000}, 1001, 4);
  ASSERT_EQ(arrays.size(), 2u);
  EXPECT_EQ(arrays[0].spec, "1-3%4");
  EXPECT_EQ(arrays[1].offset, 1001u);
  EXPECT_EQ(arrays[1].spec, "499,999%4");
  EXPECT_THROW(split_into_arrays({0}, 0, 0), Error);
}

TEST(JobArrays, ReadsMaxArraySizeFromScontrol) {
  EXPECT_EQ(parse_max_array_size("JobCompType             = jobcomp/none\n"
                                 "MaxArraySize            = 1001\nMaxJobCount = 10000\n"),
            1001u);
  EXPECT_THROW(parse_max_array_size("MaxArraySize = 0\n"), Error);
  EXPECT_THROW(parse_max_array_size("MaxJobCount = 10000\n"), Error);
}

TEST(JobArrays, ScriptRunsTheShardOfItsTaskAndPassesOptions) {
  Submission s;
  s.experiment = "e";
  s.results_dir = "/r/e";
  s.workdir = "/w";
  s.run_command = {"/bin/occam", "run", "/d/it's.toml"};
  s.shards = 7;
  s.options.partition = "gpu";
  s.options.cpus_per_task = 4;
  const std::string script = sbatch_script(s);
  EXPECT_NE(script.find("#SBATCH --partition=gpu\n"), std::string::npos) << script;
  EXPECT_NE(script.find("#SBATCH --cpus-per-task=4\n"), std::string::npos);
  EXPECT_EQ(script.find("--mem"), std::string::npos);
  EXPECT_NE(script.find("#SBATCH --output=/r/e/slurm/%A_%a.log\n"), std::string::npos);
  EXPECT_NE(script.find("exec '/bin/occam' 'run' '/d/it'\\''s.toml' --shard \"$(( $1 + "
                        "SLURM_ARRAY_TASK_ID ))/7\"\n"),
            std::string::npos)
      << script;
}

}  // namespace
}  // namespace occam
