#pragma once
// A walk over a binary glTF's (GLB) header and chunks before assimp reads it. assimp 5.2
// (Debian 12) allocates a chunk at the length its header claims, so a 4 KiB file can claim a
// 2.5 GiB JSON chunk (found by tests/fuzz/mesh_fuzz.cpp).
#include <cstdint>
#include <span>
#include <string>

namespace occam {

// For bytes that start with GLB's magic "glTF": throws occam::Error at `label` when the header is
// cut short or a chunk (glTF 2.0) or the scene block (glTF 1.0) claims more bytes than follow it.
// Anything else is left to assimp to read or report.
void check_glb_structure(std::span<const uint8_t> bytes, const std::string& label);

}  // namespace occam
