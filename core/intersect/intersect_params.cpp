#include "intersect/intersect_params.h"

#include <charconv>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

namespace occam {
namespace {

// The double a reader of `x`'s shortest decimal text gets: 0.05 for 0.05f, not 0.0500000007.
double shortest_decimal(float x) {
  const std::string text = fmt::format("{}", x);
  double d = 0;
  std::from_chars(text.data(), text.data() + text.size(), d);
  return d;
}

}  // namespace

ParamSpec knob_spec(const IntersectKnob& knob) {
  static const IntersectParams defaults;
  const auto [type, value] = std::visit(
      [](auto member) -> std::pair<ParamType, ParamValue> {
        const auto x = defaults.*member;
        if constexpr (std::is_same_v<decltype(x), const float>)
          return {ParamType::kFloat, shortest_decimal(x)};
        else
          return {ParamType::kInt, int64_t(x)};
      },
      knob.member);
  return ParamSpec{knob.name, type, value, knob.doc, knob.min, knob.max};
}

std::vector<ParamSpec> intersect_knob_specs() {
  std::vector<ParamSpec> specs;
  for (const IntersectKnob& knob : kIntersectKnobs) specs.push_back(knob_spec(knob));
  return specs;
}

std::vector<IntersectKnob> knobs_read_by(Method m) {
  std::vector<IntersectKnob> knobs;
  for (const IntersectKnob& knob : kIntersectKnobs)
    if (knob.read_by & method_bit(searched_as(m))) knobs.push_back(knob);
  return knobs;
}

IntersectParams intersect_params_from(
    const std::function<const ParamValue&(const std::string& name)>& value_of) {
  IntersectParams params;
  for (const IntersectKnob& knob : kIntersectKnobs) {
    const ParamValue& value = value_of(knob.name);
    std::visit(
        [&](auto member) {
          auto& field = params.*member;
          if constexpr (std::is_same_v<std::decay_t<decltype(field)>, float>)
            field = float(number_of(value));
          else
            field = int(std::get<int64_t>(value));
        },
        knob.member);
  }
  return params;
}

}  // namespace occam
