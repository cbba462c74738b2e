#pragma once
// The search methods' knobs, each defined once: its member of IntersectParams with the default,
// and its row of kIntersectKnobs with the key, range, doc and the methods that read it. The
// experiment schema's [intersect] keys, the stages' IntersectParams, `occam methods describe`
// and `occam compare`'s flags are all made from that row.
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "intersect/method.h"
#include "params/param.h"

namespace occam {

// The knobs every search method shares (McGuire's, made sweepable).
struct IntersectParams {
  // Image-space step for curve, dda and the grouped march of hierarchical (its walk of the
  // pyramid visits texels instead).
  float stride_px = 1.0f;
  // Probes per ray, all levels counted; hierarchical's walk also stops after
  // device::kWalkCellsPerStep times as many pyramid cells.
  int max_steps = 1024;
  int refine_steps = 8;     // bisection steps after a crossing
  float thickness = 0.05f;  // accepted depth behind a surface, in bounding radii
};

// A set of methods, one bit per Method.
using MethodSet = uint32_t;
constexpr MethodSet method_bit(Method m) {
  return MethodSet(1) << uint32_t(m);
}
inline constexpr MethodSet kSearchMethods = method_bit(Method::kLinearBinary) |
                                            method_bit(Method::kDda) | method_bit(Method::kCurve) |
                                            method_bit(Method::kHierarchical);

// One knob: the key "intersect.<name>", its member (float is a number, int an integer key), its
// inclusive range, its one-line doc, the methods that read it and `occam compare`'s flag for it
// (empty: none). The default is the member's initialiser above.
struct IntersectKnob {
  const char* name;
  std::variant<float IntersectParams::*, int IntersectParams::*> member;
  double min, max;
  const char* doc;
  MethodSet read_by;
  const char* compare_flag = "";
};

// Adding a knob: a member above, a row here, and the code that reads it. The rows' order is the
// schema's (and so the order of messages listing the keys). A knob the search text reads
// (shaders/common/impostor_search.glsl, pyramid_walk.glsl, run by the kernels and by the CPU
// reference) also needs a member of SearchBlock in shaders/device_interface.h (whose layout
// tests/layout/device_layout_test.cpp checks against the SPIR-V), filled from IntersectParams in
// fill_search_block (intersect/search_block.h), for the kernels and the CPU reference alike.
inline constexpr std::array kIntersectKnobs = {
    IntersectKnob{"stride_px", &IntersectParams::stride_px, 0.05, 64.0, "image-space step, pixels",
                  kSearchMethods, "--stride"},
    IntersectKnob{"thickness", &IntersectParams::thickness, 0.0, 10.0,
                  "accepted depth behind a surface, bounding radii", kSearchMethods, "--thickness"},
    IntersectKnob{"max_steps", &IntersectParams::max_steps, 1.0, double(1 << 20), "steps per ray",
                  kSearchMethods, "--max-steps"},
    IntersectKnob{"refine_steps", &IntersectParams::refine_steps, 0.0, 64.0,
                  "bisection steps after a crossing", kSearchMethods},
};

// The knob's key spec: type from its member, default from IntersectParams{} (a float as the
// shortest decimal that reads back to it, so 0.05f is the key's 0.05).
ParamSpec knob_spec(const IntersectKnob& knob);
// Every knob's spec, in the table's order: the schema's [intersect] keys besides method and device.
std::vector<ParamSpec> intersect_knob_specs();
// The knobs `m` reads, in the table's order.
std::vector<IntersectKnob> knobs_read_by(Method m);

// IntersectParams from checked values: `value_of(name)` gives each knob's value by its bare name
// (the stages look up "intersect.<name>" in a point), of the spec's type.
IntersectParams intersect_params_from(
    const std::function<const ParamValue&(const std::string& name)>& value_of);

}  // namespace occam
