#include "scene/mesh_precheck.h"

#include <cctype>
#include <fstream>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "util/error.h"
#include "util/suggest.h"

namespace occam {
namespace {

uint32_t u32_at(std::span<const uint8_t> bytes, size_t at) {
  return uint32_t(bytes[at]) | uint32_t(bytes[at + 1]) << 8 | uint32_t(bytes[at + 2]) << 16 |
         uint32_t(bytes[at + 3]) << 24;
}

bool starts_with(std::span<const uint8_t> bytes, std::string_view prefix) {
  return bytes.size() >= prefix.size() &&
         std::string_view(reinterpret_cast<const char*>(bytes.data()), prefix.size()) == prefix;
}

// Where a glTF's JSON may open: past a UTF-8 byte order mark and whitespace.
size_t json_start(std::span<const uint8_t> bytes) {
  size_t at = starts_with(bytes, "\xEF\xBB\xBF") ? 3 : 0;
  while (at < bytes.size() &&
         std::string_view(" \t\r\n").find(char(bytes[at])) != std::string_view::npos)
    ++at;
  return at;
}

// assimp's PLY reader takes any file whose first three letters are "ply", in any case.
bool starts_as_ply(std::span<const uint8_t> bytes) {
  return bytes.size() >= 3 && std::tolower(bytes[0]) == 'p' && std::tolower(bytes[1]) == 'l' &&
         std::tolower(bytes[2]) == 'y';
}

}  // namespace

void check_glb_structure(std::span<const uint8_t> bytes, const std::string& label) {
  constexpr size_t kHeaderBytes = 12, kChunkHeaderBytes = 8;
  if (!starts_with(bytes, "glTF")) return;
  const auto fail = [&](const std::string& what) {
    throw Error(SourceLocation{label},
                fmt::format("binary glTF of {} bytes: {} (expected a well-formed GLB file)",
                            bytes.size(), what));
  };
  if (bytes.size() < kHeaderBytes + kChunkHeaderBytes) fail("the header is cut short");
  // Lengths are checked against the bytes there are, not the declared total: assimp reads past
  // a declared length that is too short, and some files (assimp-testmodels' glTF 1.0
  // BoxTextured.glb) declare one a little longer than themselves.
  // assimp reads the JSON part through to a terminator it does not have unless the part opens
  // an object, and takes any version for one of the two it knows.
  const auto expect_json = [&](size_t at, uint32_t part) {
    if (part < 2 || bytes[at] != '{')
      fail(fmt::format("its JSON of {} bytes at byte {} does not open an object", part, at));
  };
  const uint32_t version = u32_at(bytes, 4);
  if (version == 1) {  // glTF 1.0: one scene (JSON) block after a 20-byte header
    const uint32_t scene = u32_at(bytes, 12);
    if (scene > bytes.size() - 20)
      fail(fmt::format("its scene of {} bytes runs past the end", scene));
    expect_json(20, scene);
    return;
  }
  if (version != 2) fail(fmt::format("version {}, where GLB has 1 or 2", version));
  // glTF 2.0: chunks of (length, type, data) up to the declared length, the first (the JSON)
  // always read.
  if (u32_at(bytes, 16) != 0x4E4F534Au) fail("its first chunk is not JSON");
  const uint32_t length = u32_at(bytes, 8);
  for (size_t at = kHeaderBytes; at == kHeaderBytes || at < length;) {
    if (bytes.size() - at < kChunkHeaderBytes) return;  // assimp reports a missing chunk
    const uint32_t chunk = u32_at(bytes, at);
    if (chunk > bytes.size() - at - kChunkHeaderBytes)
      fail(fmt::format("the chunk at byte {} claims {} bytes, past the end", at, chunk));
    if (at == kHeaderBytes) expect_json(at + kChunkHeaderBytes, chunk);
    at += kChunkHeaderBytes + chunk;
  }
}

void check_ply_header(std::span<const uint8_t> bytes, const std::string& label) {
  if (!starts_as_ply(bytes)) return;
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  constexpr std::string_view kEnd = "end_header";
  for (size_t at = text.find(kEnd); at != std::string_view::npos; at = text.find(kEnd, at + 1)) {
    const bool line_start = text[at - 1] == '\n' || text[at - 1] == '\r';
    const size_t after = at + kEnd.size();
    const bool line_end = after == text.size() ||
                          std::string_view(" \t\r\n").find(text[after]) != std::string_view::npos;
    if (line_start && line_end) return;
  }
  throw Error(SourceLocation{label},
              fmt::format("PLY file of {} bytes has no end_header line (expected a PLY header "
                          "ended by end_header)",
                          bytes.size()));
}

void check_format_signature(std::span<const uint8_t> bytes, const std::string& format_given,
                            const std::string& label) {
  const std::string format = lowercase(format_given);  // assimp takes its hint in any case
  if (format == "glb") {
    if (!starts_with(bytes, "glTF"))
      throw Error(SourceLocation{label},
                  "not a binary glTF: expected the 4 bytes \"glTF\" at its start (a glTF in JSON "
                  "is a .gltf file)");
    return;
  }
  if (format == "ply") {
    if (!starts_as_ply(bytes))
      throw Error(SourceLocation{label},
                  "not a PLY file: expected the 3 letters \"ply\" at its start");
    return;
  }
  if (format != "gltf") return;
  const size_t at = json_start(bytes);
  if (at == bytes.size() || bytes[at] != '{')
    throw Error(SourceLocation{label},
                fmt::format("not a glTF in JSON: expected '{{' at byte {} (a glTF file is a JSON "
                            "object)",
                            at));
}

void check_file_signature(const std::filesystem::path& path) {
  const std::string format = lowercase(path.extension().string());
  if (format != ".glb" && format != ".gltf" && format != ".ply") return;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(SourceLocation{path.string()}, "cannot open the mesh file");
  constexpr size_t kHeadBytes = size_t(64) << 10;  // enough to pass a glTF's whitespace
  std::vector<uint8_t> head(kHeadBytes);
  in.read(reinterpret_cast<char*>(head.data()), std::streamsize(head.size()));
  head.resize(size_t(in.gcount()));
  // Whitespace all the way past what was read is left to assimp to judge.
  if (head.size() == kHeadBytes && in.peek() != EOF && json_start(head) == head.size()) return;
  check_format_signature(head, format.substr(1), path.string());
}

void precheck_mesh_bytes(std::span<const uint8_t> bytes, const std::string& format,
                         const std::string& label) {
  check_format_signature(bytes, format, label);
  check_glb_structure(bytes, label);
  check_ply_header(bytes, label);
}

}  // namespace occam
