// A --set flag's text applied to a small descriptor, then planned: key=value parsing, key
// spelling, coercion, range checks and the sweep rewriting of apply_override.
#include "experiment/plan/plan.h"
#include "experiment/spec/descriptor.h"
#include "fuzz_entry.h"
#include "params/value_parse.h"

namespace {

constexpr const char* kBase = R"(
[experiment]
name = "fuzz"
[scene]
object = "procedural:cube"
eye_resolution = 16
[impostor]
resolution = 16
[sweep]
"impostor.camera" = ["pinhole", "spoc"]
[[sweep.zip]]
"intersect.stride_px" = [1.0, 2.0]
"intersect.thickness" = [0.05, 0.1]
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static occam::PlannedObjects objects;
  return occam::fuzz::expect_success_or_error([&] {
    occam::Descriptor d = occam::parse_descriptor(kBase, "base.toml");
    const auto [key, value] = occam::parse_assignment(occam::fuzz::as_text(data, size), "--set");
    occam::apply_override(d, key, value, occam::SourceLocation{"--set " + key});
    occam::make_plan(d, {.max_points = 64, .objects = &objects});
  });
}
