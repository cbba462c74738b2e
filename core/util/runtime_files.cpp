#include "util/runtime_files.h"

#include <cstdlib>
#include <system_error>

#include <fmt/format.h>

#include "util/error.h"

namespace occam {
namespace {

constexpr const char* kDataSubfolder = "share/occam";

}  // namespace

std::filesystem::path executable_path() {
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw Error(SourceLocation{"/proc/self/exe"},
                fmt::format("cannot find the running program ({}); set OCCAM_DATA_DIR to the "
                            "run-time data folder",
                            ec.message()));
  return exe;
}

std::filesystem::path data_directory_beside(const std::filesystem::path& executable) {
  const std::filesystem::path folder = executable.parent_path();
  const std::filesystem::path candidates[] = {folder / kDataSubfolder,
                                              (folder / ".." / kDataSubfolder).lexically_normal()};
  for (const std::filesystem::path& c : candidates)
    if (std::filesystem::is_directory(c)) return c;
  throw Error(SourceLocation{executable.string()},
              fmt::format("no run-time data folder beside this program (looked for {} and {}); "
                          "build the project, `cmake --install` it, or set OCCAM_DATA_DIR",
                          candidates[0].string(), candidates[1].string()));
}

std::filesystem::path data_directory() {
  if (const char* dir = std::getenv("OCCAM_DATA_DIR"); dir && *dir) {
    if (!std::filesystem::is_directory(dir))
      throw Error(SourceLocation{"OCCAM_DATA_DIR"},
                  fmt::format("'{}' is not a folder; expected the run-time data folder "
                              "(<prefix>/share/occam)",
                              dir));
    return dir;
  }
  return data_directory_beside(executable_path());
}

std::filesystem::path runtime_file(const std::filesystem::path& relative) {
  const std::filesystem::path dir = data_directory();
  const std::filesystem::path path = dir / relative;
  if (!std::filesystem::exists(path))
    throw Error(SourceLocation{path.string()},
                fmt::format("run-time file missing from the data folder {}", dir.string()));
  return path;
}

}  // namespace occam
