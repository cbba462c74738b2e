#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "intersect/method.h"

namespace occam::cli {

std::function<int()> add_methods_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("methods", "List the intersection methods and what each does");
  auto* describe = cmd->add_subcommand("describe", "Print one intersection method's description");
  auto name = std::make_shared<std::string>();
  describe->add_option("name", *name, "method name")->required();
  return [=]() {
    if (describe->parsed()) {
      const Method m = parse_method(*name, SourceLocation{"occam methods describe"});
      fmt::print("{}: {}\n", method_name(m), method_description(m));
      return 0;
    }
    for (Method m : kAllMethods) fmt::print("{}: {}\n\n", method_name(m), method_description(m));
    return 0;
  };
}

}  // namespace occam::cli
