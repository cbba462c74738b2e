#include "cli/usage.h"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "util/suggest.h"

namespace occam::cli {
namespace {

std::vector<std::string> command_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  return names;
}

}  // namespace

std::optional<std::string> unknown_command(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;
  const std::string word = argv[1];
  const std::vector<std::string> names = command_names(app);
  for (const std::string& n : names)
    if (n == word) return std::nullopt;
  return fmt::format("unknown command '{}'{}; expected one of: {}", word, did_you_mean(word, names),
                     join(names, ", "));
}

std::optional<std::string> option_suggestion(const CLI::App& app, int argc, char** argv) {
  const CLI::App* command = &app;
  if (argc >= 2)
    for (const CLI::App* sub : app.get_subcommands({}))
      if (sub->get_name() == argv[1]) command = sub;
  std::vector<std::string> options;
  for (const CLI::Option* o : command->get_options())
    for (const std::string& name : o->get_lnames()) options.push_back("--" + name);
  for (int i = 1; i < argc; ++i) {
    const std::string arg = std::string(argv[i]).substr(0, std::string(argv[i]).find('='));
    if (arg.rfind("--", 0) != 0 || std::find(options.begin(), options.end(), arg) != options.end())
      continue;
    const std::string hint = did_you_mean(arg, options);
    const std::string where = command == &app ? "occam" : "occam " + command->get_name();
    return fmt::format("unknown option '{}' for `{}`{}; expected one of: {}", arg, where, hint,
                       join(options, ", "));
  }
  return std::nullopt;
}

}  // namespace occam::cli
