#pragma once
// What built this binary and from which source, for manifests and EXR headers.
#include <map>
#include <string>

namespace occam {

std::string git_revision();  // "<sha>[-dirty]", or "unknown" outside a git checkout
std::string compiler_version();
std::map<std::string, std::string> build_metadata();  // occam version, git revision, compiler

}  // namespace occam
