#pragma once
// The occam subcommands. Each registers its flags on the CLI11 app and returns the callback
// that runs it; main() maps exceptions to a message and a non-zero exit.
#include <functional>

namespace CLI {
class App;
}

namespace occam::cli {

std::function<int()> add_render_command(CLI::App& app);
std::function<int()> add_cameras_command(CLI::App& app);
std::function<int()> add_run_command(CLI::App& app);
std::function<int()> add_compare_command(CLI::App& app);
std::function<int()> add_report_command(CLI::App& app);

}  // namespace occam::cli
