#include "store/store_layout.h"

#include <algorithm>
#include <fstream>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "util/error.h"

namespace occam::store {
namespace {

// The manifests of a store: the whole run's and every shard's.
std::vector<std::filesystem::path> manifests(const std::filesystem::path& store) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::exists(store / kManifestFile)) files.push_back(store / kManifestFile);
  std::error_code ec;
  if (std::filesystem::is_directory(store / kShardsFolder, ec))
    for (const auto& e : std::filesystem::directory_iterator(store / kShardsFolder))
      if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

void check_schema_version(const std::filesystem::path& store) {
  for (const std::filesystem::path& file : manifests(store)) {
    const SourceLocation where{file.string()};
    nlohmann::json manifest;
    try {
      manifest = nlohmann::json::parse(std::ifstream(file));
    } catch (const nlohmann::json::exception& e) {
      throw Error(where, std::string("malformed manifest: ") + e.what());
    }
    if (!manifest.is_object()) throw Error(where, "malformed manifest: expected a JSON object");
    const nlohmann::json version = manifest.value(kSchemaVersionKey, nlohmann::json(1));
    if (version.is_number_integer() && version.get<int64_t>() == kSchemaVersion) continue;
    throw Error(where, fmt::format("results store of schema version {}, expected {}: this occam "
                                   "neither reads nor overwrites it; move the folder away or "
                                   "write to another --results root",
                                   version.dump(), kSchemaVersion));
  }
}

}  // namespace occam::store
