#include <CLI/CLI.hpp>

#include "cli/commands.h"

namespace occam::cli {

CLI::Validator output_folder() {
  return CLI::Validator(
      [](const std::string& path) -> std::string {
        return path.empty() ? "an empty path; expected a folder (an empty one would write into "
                              "the current folder)"
                            : "";
      },
      "FOLDER");
}

}  // namespace occam::cli
