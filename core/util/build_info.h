#pragma once
// What built this binary and from which source, for manifests, EXR headers and resuming: all of
// it fixed at build time (core/util/source_stamp.cmake), never read from the tree at run time,
// so a binary reports what it was built from wherever it runs.
#include <map>
#include <string>

namespace occam {

// Written by the build into generated/source_stamp.cpp.
extern const char* const kSourceStamp;    // SHA-256 over core/, cameras/ and shaders/
extern const char* const kBuildRevision;  // "<sha>[-dirty]" when those last changed, or "unknown"

std::string source_stamp();
std::string git_revision();
std::string compiler_version();
// occam version, source stamp, git revision, compiler.
std::map<std::string, std::string> build_metadata();

}  // namespace occam
