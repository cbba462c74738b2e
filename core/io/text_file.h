#pragma once
// Reading a file a user names: what is not a regular file (a folder, a device such as /dev/zero,
// a FIFO that would block the read) is refused by what it is, before it is opened, and a text
// file is read only up to a bound, so a wrong path ends in a clear error, not in a hang or in
// gigabytes of memory.
#include <cstddef>
#include <filesystem>
#include <string>

namespace occam {

// Why `path` is not a regular file ("is a folder", "is a FIFO (named pipe), not a regular
// file", or "cannot read it: " and the system's reason, such as "No such file or directory");
// "" when it is one. Links are followed.
std::string not_a_regular_file(const std::filesystem::path& path);

// The whole of the regular file `path`, at most `max_bytes` of it; an Error at `path` otherwise,
// saying what it is or why it cannot be read (with the system's reason), or the bound it is over.
// `what` is what was expected, for messages ("an experiment descriptor (.toml file)").
std::string read_text_file(const std::filesystem::path& path, size_t max_bytes,
                           const std::string& what);

}  // namespace occam
