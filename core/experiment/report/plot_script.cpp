#include "experiment/report/plot_script.h"

#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

#include "util/error.h"
#include "util/runtime_files.h"

namespace occam {
namespace {

std::string python() {
  // Debian's interpreter carries python3-matplotlib; another python3 on PATH may not.
  return std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

}  // namespace

bool run_plot_script(const std::string& script, const std::filesystem::path& folder) {
  std::filesystem::path path;
  try {
    path = runtime_file(std::filesystem::path("experiments") / script);
  } catch (const Error& e) {
    // A broken install costs the plots, not the report of what was computed.
    fmt::print(stderr, "plots: {}\n", e.what());
    return false;
  }
  const std::string command =
      fmt::format("'{}' '{}' '{}' 2>&1", python(), path.string(), folder.string());
  std::fflush(stdout);  // what was printed before stays ahead of the script's lines
  return std::system(command.c_str()) == 0;
}

}  // namespace occam
