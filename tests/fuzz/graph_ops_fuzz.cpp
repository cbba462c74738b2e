// The graph camera's operation string, parsed and built into frusta with every refusal check
// (planes that miss, eyes on the wrong side, overlapping pieces), then a projection through it.
#include "cameras/registry.h"
#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return occam::fuzz::expect_success_or_error([&] {
    occam::ParamSet p(occam::SourceLocation{"fuzz"});
    p.set("ops", occam::fuzz::as_text(data, size));
    const auto camera = occam::make_camera<double>("graph", p);
    camera->project(glm::dvec3(0.1, 0.2, 0.0));
  });
}
