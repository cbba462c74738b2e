// A mesh file's bytes through assimp from memory, in the format this target was built for
// (OCCAM_FUZZ_MESH_FORMAT: obj, ply, gltf, glb, dae), then normalized as the scene stage does.
// The import runs in this process, the code load_mesh_from_memory's child runs (its child
// process has tests of its own, tests/isolated_import_test.cpp): a fork per input would cost
// more than the parse. libFuzzer's -timeout and -rss_limit_mb stand in for the child's limits
// (tests/fuzz/run.sh).
#include <span>

#include "fuzz_entry.h"
#include "scene/mesh_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return occam::fuzz::expect_success_or_error([&] {
    occam::import_mesh_in_process(std::span<const uint8_t>(data, size), OCCAM_FUZZ_MESH_FORMAT,
                                  {.normalize_to_unit_sphere = true});
  });
}
