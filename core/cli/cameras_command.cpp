#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cameras/registry.h"
#include "cli/commands.h"

namespace occam::cli {

void print_param_rows(const std::vector<ParamSpec>& specs) {
  for (const ParamSpec& s : specs)
    fmt::print("  {:<12} {:<7} default {:<16} {} ({})\n", s.name, type_name(s.type),
               to_string(s.default_value), s.doc, s.expected());
}

namespace {

void print_camera(const CameraEntry& e) {
  fmt::print("{}: {}\n", e.name, e.summary);
  print_param_rows(e.parameters().specs());
}

}  // namespace

std::function<int()> add_cameras_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("cameras", "List the registered camera models and their parameters");
  auto* describe = cmd->add_subcommand("describe", "Print one camera model's parameter table");
  auto name = std::make_shared<std::string>();
  describe->add_option("name", *name, "camera model name")->required();
  return [=]() {
    if (describe->parsed()) {
      print_camera(find_camera(*name, SourceLocation{"occam cameras describe"}));
      return 0;
    }
    for (const CameraEntry& e : camera_registry()) {
      print_camera(e);
      fmt::print("\n");
    }
    return 0;
  };
}

}  // namespace occam::cli
