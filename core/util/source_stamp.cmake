# Writes the code version a binary carries (util/build_info.h): a SHA-256 over the sources it is
# built from, each file by its path and contents, and the git revision at build time. Run by the
# build (core/CMakeLists.txt) whenever one of those files changes, so a stale binary never claims
# the tree's newer code.
#   cmake -DLIST=<file of paths> -DSOURCE_DIR=<root> -DOUT=<source_stamp.cpp> -P source_stamp.cmake
file(STRINGS "${LIST}" files)
list(SORT files)
set(all "")
foreach(f IN LISTS files)
  file(SHA256 "${f}" h)
  file(RELATIVE_PATH rel "${SOURCE_DIR}" "${f}")
  string(APPEND all "${rel} ${h}\n")
endforeach()
string(SHA256 stamp "${all}")

set(revision "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse HEAD
                  OUTPUT_VARIABLE sha OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
  if(rc EQUAL 0 AND sha)
    set(revision "${sha}")
    execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" status --porcelain
                            --untracked-files=no -- . ":(exclude)results"
                    OUTPUT_VARIABLE changes ERROR_QUIET)
    if(changes)
      string(APPEND revision "-dirty")
    endif()
  endif()
endif()

set(text "// Generated at build time by core/util/source_stamp.cmake; do not edit.\n#include \"util/build_info.h\"\n\nnamespace occam {\nconst char* const kSourceStamp = \"${stamp}\";\nconst char* const kBuildRevision = \"${revision}\";\n}  // namespace occam\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
