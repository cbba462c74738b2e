#include "util/build_info.h"

#include <fmt/format.h>

namespace occam {

std::string source_stamp() {
  return kSourceStamp;
}

std::string git_revision() {
  return kBuildRevision;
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
          {"occam.source_stamp", source_stamp()},
          {"occam.git_revision", git_revision()},
          {"occam.compiler", compiler_version()}};
}

}  // namespace occam
