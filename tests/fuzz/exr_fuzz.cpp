// An EXR file's bytes through occam's reader (OpenEXR underneath), from a file in the
// process's own temporary folder, with a small value limit: a header may claim any data window,
// and allocating the default limit's 1 GiB for every such input would make an execution cost the
// allocation instead of the parsing.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "fuzz_entry.h"
#include "io/exr.h"

namespace {
constexpr int64_t kFuzzMaxValues = int64_t(1) << 22;  // 16 MiB of 32-bit channels
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                            ("occam_fuzz_" + std::to_string(::getpid()) + ".exr");
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return occam::fuzz::expect_success_or_error(
      [&] { occam::read_exr(path, {.max_values = kFuzzMaxValues}); });
}
