#pragma once
// Checks on a mesh file's bytes before assimp reads them, for faults of assimp 5.2 (Debian 12)
// that tests/fuzz/mesh_fuzz.cpp found and that a look at the structure sees coming: a binary
// glTF (GLB) chunk is allocated at the length its header claims (a 4 KiB file claimed a 2.5 GiB
// JSON chunk), a glTF that is not JSON is read past its end, and a PLY header with no end_header
// line is read forever.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace occam {

// For bytes that start with GLB's magic "glTF": throws occam::Error at `label` when the header is
// cut short, the version is neither 1 nor 2, a chunk (glTF 2.0) or the scene block (glTF 1.0)
// claims more bytes than follow it, or the JSON part (the first chunk, or the scene) is not JSON
// that opens an object.
void check_glb_structure(std::span<const uint8_t> bytes, const std::string& label);
// For bytes that start with "ply" (in any case, as assimp's PLY reader takes them): throws
// occam::Error at `label` when no line of the file is end_header.
void check_ply_header(std::span<const uint8_t> bytes, const std::string& label);
// For bytes read as `format` "glb", "gltf" or "ply" (in any case): throws occam::Error at
// `label` unless they start as that format must: with GLB's magic "glTF", with '{' for glTF's
// JSON (after whitespace or a UTF-8 byte order mark), with "ply" for PLY. assimp 5.2's glTF
// readers take anything else as JSON and read past the end of the buffer, and its PLY reader
// reads a ".ply" that starts otherwise on and on (tests/fuzz found both); other formats pass.
// load_mesh checks a file's first bytes so too (check_file_signature).
void check_format_signature(std::span<const uint8_t> bytes, const std::string& format,
                            const std::string& label);
// check_format_signature on the first 64 KiB of a .glb, .gltf or .ply file (its extension, in
// any case, names the format), for load_mesh; throws occam::Error at the path when it cannot be
// opened. A file whose first 64 KiB are all whitespace is left to assimp.
void check_file_signature(const std::filesystem::path& path);
// All three, on bytes read as `format`; what none recognizes is left to assimp to read or report.
void precheck_mesh_bytes(std::span<const uint8_t> bytes, const std::string& format,
                         const std::string& label);

}  // namespace occam
