#pragma once
// `occam merge`: rebuilds results.csv and results.jsonl from whatever point folders exist, and
// manifest.json from the shards' manifests, so shards never write a shared file themselves.
#include <filesystem>
#include <string>
#include <vector>

namespace occam {

struct MergeSummary {
  size_t points = 0, finished = 0, failed = 0;
  std::vector<std::string> unfinished;  // ids of points neither finished nor failed
};

// Throws an Error for a store of another schema version (store/store_layout.h), before writing.
MergeSummary merge_results(const std::filesystem::path& dir);

}  // namespace occam
