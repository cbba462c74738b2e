#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cameras/registry.h"
#include "cli/commands.h"
#include "experiment/spec/point_settings.h"
#include "intersect/intersect_params.h"
#include "intersect/method.h"

namespace occam::cli {
namespace {

// The method's description, then the [intersect] keys it reads with their defaults and ranges.
void print_method(Method m) {
  fmt::print("{}: {}\n", method_name(m), method_description(m));
  if (m == Method::kHierarchical) {
    fmt::print("  on the registered cameras:\n");
    for (const CameraEntry& e : camera_registry())
      fmt::print("    {}: {}\n", e.name,
                 hierarchical_walk_name(hierarchical_walk(make_camera<double>(e, {})->caps())));
  }
  std::vector<ParamSpec> knobs;
  for (const IntersectKnob& knob : knobs_read_by(m)) knobs.push_back(knob_spec(knob));
  for (ParamSpec& key : cube_probe_specs_read_by(m)) knobs.push_back(std::move(key));
  if (knobs.empty()) {
    fmt::print("  reads no [intersect] knobs\n");
    return;
  }
  fmt::print("  reads [intersect]:\n");
  print_param_rows(knobs);
}

}  // namespace

std::function<int()> add_methods_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("methods", "List the intersection methods and what each does");
  auto* describe = cmd->add_subcommand(
      "describe", "Print one intersection method's description and the knobs it reads");
  auto name = std::make_shared<std::string>();
  describe->add_option("name", *name, "method name")->required();
  return [=]() {
    if (describe->parsed()) {
      print_method(parse_method(*name, SourceLocation{"occam methods describe"}));
      return 0;
    }
    for (Method m : kAllMethods) {
      print_method(m);
      fmt::print("\n");
    }
    return 0;
  };
}

}  // namespace occam::cli
