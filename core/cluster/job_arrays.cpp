#include "cluster/job_arrays.h"

#include <sstream>

#include <fmt/format.h>

#include "util/error.h"

namespace occam {

std::string compress_ranges(const std::vector<size_t>& ids) {
  std::string s;
  for (size_t i = 0; i < ids.size();) {
    size_t j = i;
    while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
    s += (s.empty() ? "" : ",") +
         (j == i ? std::to_string(ids[i]) : fmt::format("{}-{}", ids[i], ids[j]));
    i = j + 1;
  }
  return s;
}

std::vector<JobArray> split_into_arrays(const std::vector<size_t>& shards, size_t max_array_size,
                                        size_t throttle) {
  if (max_array_size == 0) throw Error("MaxArraySize is 0: this cluster does not run job arrays");
  std::vector<JobArray> arrays;
  for (size_t shard : shards) {
    const size_t offset = shard / max_array_size * max_array_size;
    if (arrays.empty() || arrays.back().offset != offset) arrays.push_back({offset, {}, ""});
    arrays.back().shards.push_back(shard);
  }
  for (JobArray& a : arrays) {
    std::vector<size_t> tasks;
    for (size_t shard : a.shards) tasks.push_back(shard - a.offset);
    a.spec = compress_ranges(tasks) + (throttle ? fmt::format("%{}", throttle) : "");
  }
  return arrays;
}

size_t parse_max_array_size(const std::string& config) {
  std::istringstream lines(config);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("MaxArraySize", 0) != 0) continue;
    const size_t eq = line.find('=');
    size_t value = 0;
    if (eq != std::string::npos && std::istringstream(line.substr(eq + 1)) >> value && value > 0)
      return value;
    throw Error(
        fmt::format("scontrol show config: MaxArraySize is \"{}\": this cluster does not "
                    "run job arrays",
                    eq == std::string::npos ? line : line.substr(eq + 1)));
  }
  throw Error("scontrol show config: no MaxArraySize line");
}

}  // namespace occam
