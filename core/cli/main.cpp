// occam: depth impostors captured by pinhole and non-pinhole cameras.
#include <cstdio>
#include <filesystem>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "cli/usage.h"
#include "experiment/run/runner.h"
#include "store/writer_lock.h"
#include "util/error.h"

namespace {

// Builds the command line, parses it and runs the command given. Everything here runs inside
// main's error handling: an option's default may read the data folder and fail too.
int run_command_line(int argc, char** argv) {
  CLI::App app{"occam: depth impostors captured by pinhole and non-pinhole cameras"};
  app.require_subcommand(1);
  std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
  auto add = [&](std::function<int()> (*adder)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    auto run = adder(app);
    commands.emplace_back(app.get_subcommands({})[before], std::move(run));
  };
  add(occam::cli::add_render_command);
  add(occam::cli::add_cameras_command);
  add(occam::cli::add_methods_command);
  add(occam::cli::add_run_command);
  add(occam::cli::add_compare_command);
  add(occam::cli::add_report_command);
  add(occam::cli::add_submit_command);
  add(occam::cli::add_status_command);
  add(occam::cli::add_merge_command);
  add(occam::cli::add_score_command);
  app.set_version_flag("--version", [] { return "occam " + occam::code_version(); });
  if (const auto unknown = occam::cli::unknown_command(app, argc, argv)) {
    fmt::print(stderr, "occam: error: {}\n", *unknown);
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are answers; every other parse error is a usage error: exit 2.
    if (e.get_exit_code() == 0) return app.exit(e);
    app.exit(e);
    if (const auto hint = occam::cli::option_suggestion(app, argc, argv))
      fmt::print(stderr, "occam: error: {}\n", *hint);
    return 2;
  }
  for (auto& [sub, run] : commands)
    if (sub->parsed()) return run();
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run_command_line(argc, argv);
  } catch (const occam::store::StoreBusy& e) {
    std::fflush(stdout);
    fmt::print(stderr, "occam: error: {}\n", e.what());
    return occam::store::kBusyExitStatus;
  } catch (const occam::Error& e) {
    std::fflush(stdout);  // keep what was said before the error ahead of it
    fmt::print(stderr, "occam: error: {}\n", e.what());
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A results root that is a file, a folder without write permission, a name too long: the
    // user's to fix, so name the path.
    std::fflush(stdout);
    fmt::print(stderr, "occam: error: {}: {} (expected a folder occam can create and write)\n",
               e.path1().string(), e.code().message());
    return 2;
  } catch (const std::exception& e) {
    std::fflush(stdout);
    fmt::print(stderr, "occam: internal error: {}\n", e.what());
    return 3;
  }
}
