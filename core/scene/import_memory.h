#pragma once
// How much memory the mesh import child may take. assimp allocates what a malformed file claims
// (an 859-byte PLY asked for 4.4 GiB), and the parent's watch of the child's resident memory
// stops it only at 3/4 of the machine. An address-space limit (RLIMIT_AS) in proportion to the
// file makes such an allocation fail at once, as a located error.
#include <cstdint>
#include <filesystem>

namespace occam {

// What an import may read per byte of its files, and at least: assimp's scene, its
// post-processing copies and occam's mesh of a well-formed file stay far below both.
constexpr uint64_t kImportBytesPerFileByte = 64;
constexpr uint64_t kImportMinimumBudget = uint64_t(1) << 30;  // 1 GiB

// The address space the child importing `path` may add to what it inherits: `mib` MiB when it is
// above 0 (scene.import_memory), else kImportBytesPerFileByte times the bytes of the file and of
// the files beside it that share its stem (an OBJ's .mtl, a glTF's .bin), at least
// kImportMinimumBudget.
uint64_t import_budget_for_file(const std::filesystem::path& path, int64_t mib = 0);
// The same for a file's bytes held in memory.
uint64_t import_budget_for_bytes(uint64_t bytes, int64_t mib = 0);

}  // namespace occam
