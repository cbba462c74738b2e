#include "util/build_info.h"

#include <array>
#include <cstdio>
#include <memory>

#include <fmt/format.h>

namespace occam {
namespace {

std::string run(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return {};
  std::string out;
  std::array<char, 256> buf;
  while (fgets(buf.data(), int(buf.size()), pipe.get())) out += buf.data();
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

}  // namespace

std::string git_revision() {
  static const std::string rev = [] {
    const std::string dir = OCCAM_SOURCE_DIR;
    std::string sha = run(fmt::format("git -C '{}' rev-parse HEAD 2>/dev/null", dir));
    if (sha.empty()) return std::string("unknown");
    // Run output under results/ (results/reference is tracked) is not code.
    if (!run(fmt::format("git -C '{}' status --porcelain --untracked-files=no -- . "
                         "':(exclude)results' 2>/dev/null",
                         dir))
             .empty())
      sha += "-dirty";
    return sha;
  }();
  return rev;
}

std::string compiler_version() {
#if defined(__clang__)
  return fmt::format("clang {}.{}.{}", __clang_major__, __clang_minor__, __clang_patchlevel__);
#elif defined(__GNUC__)
  return fmt::format("g++ {}.{}.{}", __GNUC__, __GNUC_MINOR__, __GNUC_PATCHLEVEL__);
#else
  return "unknown";
#endif
}

std::map<std::string, std::string> build_metadata() {
  return {{"occam.version", OCCAM_VERSION},
          {"occam.git_revision", git_revision()},
          {"occam.compiler", compiler_version()}};
}

}  // namespace occam
