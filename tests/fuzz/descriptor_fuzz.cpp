// A descriptor's bytes, end to end through plan validation: parsing, schema and camera checks,
// sweeps (at most 64 points), object loading and the plan's view checks. Objects stay loaded
// across inputs so an execution costs the parse and the plan, not a mesh import.
#include "experiment/plan/plan.h"
#include "experiment/spec/descriptor.h"
#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static occam::PlannedObjects objects;
  return occam::fuzz::expect_success_or_error([&] {
    const occam::Descriptor d =
        occam::parse_descriptor(occam::fuzz::as_text(data, size), "fuzz.toml");
    occam::make_plan(d, {.max_points = 64, .objects = &objects});
  });
}
