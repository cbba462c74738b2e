#pragma once
// EXR images with any number of named 32-bit channels (float or uint) and string metadata, so a
// result file carries its camera parameters, point id and git revision with it.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace occam {

struct ExrChannel {
  enum class Type { kFloat, kUint };
  std::string name;  // "R", "G", "B", "A", "Z", "N.x", "id", "mask", ...
  Type type = Type::kFloat;
  std::vector<float> floats;    // used when type == kFloat, width * height, row-major from the top
  std::vector<uint32_t> uints;  // used when type == kUint
};

struct ExrImage {
  int width = 0;
  int height = 0;
  std::vector<ExrChannel> channels;
  std::map<std::string, std::string> attributes;

  ExrChannel& add_float(const std::string& name);
  ExrChannel& add_uint(const std::string& name);
  const ExrChannel* find(const std::string& name) const;
};

struct ExrReadOptions {
  // The most values (pixels times channels) a file may claim, checked before anything is
  // allocated from its header. The default takes any image occam writes (2^28 values: 1 GiB of
  // 32-bit channels); a caller reading untrusted files can ask for less.
  int64_t max_values = int64_t(1) << 28;
};

// Writes atomically (a temporary file, then a rename): a kill never leaves a half-written file.
void write_exr(const std::filesystem::path& path, const ExrImage& image);
// Throws occam::Error naming the file for an unreadable file, or one whose data window and
// channels are empty or hold more than options.max_values values.
ExrImage read_exr(const std::filesystem::path& path, const ExrReadOptions& options = {});

}  // namespace occam
