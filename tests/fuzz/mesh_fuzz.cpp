// A mesh file's bytes through assimp from memory, in the format this target was built for
// (OCCAM_FUZZ_MESH_FORMAT: obj, ply, gltf, glb, dae), then normalized as the scene stage does.
#include <span>

#include "fuzz_entry.h"
#include "scene/mesh_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return occam::fuzz::expect_success_or_error([&] {
    occam::load_mesh_from_memory(std::span<const uint8_t>(data, size), OCCAM_FUZZ_MESH_FORMAT,
                                 {.normalize_to_unit_sphere = true});
  });
}
