#pragma once
// NumPy .npy files (format 1.0): one record per row with named float64 fields, so a script with
// numpy alone (numpy.load) reads per-ray results without occam.
#include <filesystem>
#include <string>
#include <vector>

namespace occam {

struct NpyColumn {
  std::string name;  // a Python identifier
  std::vector<double> values;
};

// All columns must have the same length. Written atomically.
void write_npy_records(const std::filesystem::path& path, const std::vector<NpyColumn>& columns);

}  // namespace occam
