#include "io/exr_header_check.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "util/error.h"

namespace occam {
namespace {

constexpr uint32_t kExrMagic = 20000630;
constexpr uint32_t kMultiPartFlag = 0x1000;
constexpr size_t kMaxNameBytes = 255;  // with the long-names flag; 31 without

uint32_t u32_at(const char* p) {
  const auto* b = reinterpret_cast<const unsigned char*>(p);
  return uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
}

std::optional<uint32_t> read_u32(std::ifstream& in) {
  char b[4];
  if (!in.read(b, 4)) return std::nullopt;
  return u32_at(b);
}

// A null-terminated name; none when the file ends or the name runs past the longest allowed.
std::optional<std::string> read_name(std::ifstream& in) {
  std::string s;
  for (char c; in.get(c);) {
    if (c == '\0') return s;
    if (s.size() == kMaxNameBytes) return std::nullopt;
    s += c;
  }
  return std::nullopt;
}

// The value sizes of OpenEXR's fixed-size attribute types: it reads that many bytes whatever
// size the header states, so a header that states another would be read out of step.
std::optional<size_t> fixed_value_bytes(const std::string& type) {
  static const std::map<std::string, size_t> sizes = {{"box2i", 16},
                                                      {"box2f", 16},
                                                      {"v2i", 8},
                                                      {"v2f", 8},
                                                      {"v2d", 16},
                                                      {"v3i", 12},
                                                      {"v3f", 12},
                                                      {"v3d", 24},
                                                      {"int", 4},
                                                      {"float", 4},
                                                      {"double", 8},
                                                      {"compression", 1},
                                                      {"lineOrder", 1},
                                                      {"envmap", 1},
                                                      {"deepImageState", 1},
                                                      {"chromaticities", 32},
                                                      {"keycode", 28},
                                                      {"timecode", 8},
                                                      {"rational", 8},
                                                      {"m33f", 36},
                                                      {"m44f", 64},
                                                      {"m33d", 72},
                                                      {"m44d", 128},
                                                      {"tiledesc", 9}};
  const auto it = sizes.find(type);
  return it == sizes.end() ? std::nullopt : std::optional<size_t>(it->second);
}

// Why a value of a type OpenEXR reads by its own structure (not by the stated size) does not fill
// its stated size exactly, which would put OpenEXR's reading out of step with this walk; empty
// when it fits. `channels` counts a channel list's entries.
std::string misfit(const std::string& type, const std::vector<char>& value, int64_t& channels) {
  if (const auto fixed = fixed_value_bytes(type); fixed && value.size() != *fixed)
    return fmt::format("holds {} bytes, expected {}", value.size(), *fixed);
  if (type == "preview") {  // width, height, then 4 bytes a pixel
    if (value.size() < 8) return "is cut short";
    const uint64_t pixels = uint64_t(u32_at(value.data())) * u32_at(value.data() + 4);
    if (pixels != (value.size() - 8) / 4 || value.size() % 4 != 0)
      return fmt::format("claims {} pixels in {} bytes", pixels, value.size());
  } else if (type == "chlist") {  // entries of a name and 16 bytes, ended by an empty name
    channels = 0;
    size_t at = 0;
    for (; at < value.size() && value[at] != '\0'; ++channels) {
      const void* end = std::memchr(value.data() + at, '\0', value.size() - at);
      if (!end) return "has a channel name that does not end";
      at = size_t(static_cast<const char*>(end) - value.data()) + 1 + 16;
    }
    if (at + 1 != value.size()) return "does not end at its size";
  } else if (type == "floatvector" && value.size() % 4 != 0) {
    return fmt::format("holds {} bytes, not a whole number of floats", value.size());
  } else if (type == "idmanifest" && value.size() < 4) {
    return "is cut short";
  } else if (type == "stringvector") {  // strings, each after its length
    for (size_t at = 0; at < value.size();) {
      if (value.size() - at < 4) return "is cut short";
      const int32_t length = int32_t(u32_at(value.data() + at));
      at += 4;
      if (length < 0 || size_t(length) > value.size() - at)
        return fmt::format("holds a string of {} bytes past its size", length);
      at += size_t(length);
    }
  }
  return {};
}

}  // namespace

void check_exr_values(const std::filesystem::path& path, int64_t width, int64_t height,
                      int64_t channels, int64_t max_values) {
  max_values = std::max<int64_t>(max_values, 1);
  if (width <= 0 || height <= 0 || width > max_values / height ||
      width * height > max_values / std::max<int64_t>(channels, 1))
    throw Error(SourceLocation{path.string()},
                fmt::format("EXR data window of {} x {} pixels and {} channels is empty or over "
                            "the limit of {} values",
                            width, height, channels, max_values));
}

void check_exr_header(const std::filesystem::path& path, int64_t max_values) {
  std::error_code ec;
  const uintmax_t file_bytes = std::filesystem::file_size(path, ec);
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) return;
  const std::optional<uint32_t> magic = read_u32(in), version = read_u32(in);
  if (magic != kExrMagic || !version) return;
  const bool multi_part = (*version & kMultiPartFlag) != 0;
  // Each header is a list of (name, type, size, value) ended by an empty name; a multi-part
  // file's list of headers is ended by one more empty name.
  for (bool first = true;; first = false) {
    std::optional<std::string> name = read_name(in);
    if (!name || (name->empty() && !first)) return;
    std::optional<int64_t> width, height, channels;
    for (; name && !name->empty(); name = read_name(in)) {
      const std::optional<std::string> type = read_name(in);
      const std::optional<uint32_t> size = read_u32(in);
      if (!type || !size) return;
      const uintmax_t left = file_bytes - uintmax_t(in.tellg());
      if (int32_t(*size) < 0 || *size > left)
        throw Error(SourceLocation{path.string()},
                    fmt::format("EXR header attribute '{}' of type '{}' claims {} bytes, more "
                                "than the {} left in the file (expected a well-formed EXR file)",
                                *name, *type, int32_t(*size), left));
      std::vector<char> value(*size);
      if (!in.read(value.data(), std::streamsize(value.size()))) return;
      int64_t listed = 0;
      if (const std::string why = misfit(*type, value, listed); !why.empty())
        throw Error(SourceLocation{path.string()},
                    fmt::format("EXR header attribute '{}' of type '{}' {} (expected a "
                                "well-formed EXR file)",
                                *name, *type, why));
      if (*name == "dataWindow" && *type == "box2i") {
        const auto at = [&](size_t k) { return int64_t(int32_t(u32_at(value.data() + 4 * k))); };
        width = at(2) - at(0) + 1;
        height = at(3) - at(1) + 1;
      } else if (*name == "channels" && *type == "chlist") {
        channels = listed;
      }
    }
    // The first part is the one read (io/exr.cpp).
    if (first && width && height)
      check_exr_values(path, *width, *height, channels.value_or(1), max_values);
    if (!name || !multi_part) return;
  }
}

}  // namespace occam
