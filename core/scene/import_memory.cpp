#include "scene/import_memory.h"

#include <algorithm>
#include <system_error>

namespace occam {

uint64_t import_budget_for_bytes(uint64_t bytes, int64_t mib) {
  if (mib > 0) return uint64_t(mib) << 20;
  return std::max(kImportMinimumBudget, kImportBytesPerFileByte * bytes);
}

uint64_t import_budget_for_file(const std::filesystem::path& path, int64_t mib) {
  uint64_t bytes = 0;
  std::error_code ec;
  if (const uintmax_t size = std::filesystem::file_size(path, ec); !ec) bytes += size;
  for (const char* extension : {".mtl", ".bin"}) {
    const std::filesystem::path file = std::filesystem::path(path).replace_extension(extension);
    if (file == path) continue;
    if (const uintmax_t size = std::filesystem::file_size(file, ec); !ec) bytes += size;
  }
  return import_budget_for_bytes(bytes, mib);
}

}  // namespace occam
