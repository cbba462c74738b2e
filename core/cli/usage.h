#pragma once
// Usage errors the command-line parser reports without a suggestion: a command that does not
// exist, an option a command does not have. Each is answered with the closest name by edit
// distance and the names there are.
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace occam::cli {

// "unknown command 'frobnicate' (did you mean ...?); expected one of: ..." when the first
// argument is neither an option nor one of `app`'s subcommands; nothing otherwise.
std::optional<std::string> unknown_command(const CLI::App& app, int argc, char** argv);

// For the first argument starting with "--" that the named subcommand (or `app`) has no option
// for: its closest option.
std::optional<std::string> option_suggestion(const CLI::App& app, int argc, char** argv);

}  // namespace occam::cli
