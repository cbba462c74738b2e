#include "io/text_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "util/error.h"

namespace occam {
namespace {

std::string kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "is a folder";
  if (S_ISCHR(mode)) return "is a character device, not a regular file";
  if (S_ISBLK(mode)) return "is a block device, not a regular file";
  if (S_ISFIFO(mode)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISSOCK(mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

// "4 MiB (4194304 bytes)", or "99 bytes" for a bound that is not a whole number of MiB.
std::string size_text(size_t bytes) {
  constexpr size_t kMiB = size_t(1) << 20;
  if (bytes % kMiB != 0) return fmt::format("{} bytes", bytes);
  return fmt::format("{} MiB ({} bytes)", bytes / kMiB, bytes);
}

}  // namespace

std::string not_a_regular_file(const std::filesystem::path& path) {
  struct stat s {};
  if (::stat(path.c_str(), &s) != 0) return fmt::format("cannot read it: {}", std::strerror(errno));
  return S_ISREG(s.st_mode) ? "" : kind_of(s.st_mode);
}

std::string read_text_file(const std::filesystem::path& path, size_t max_bytes,
                           const std::string& what) {
  const SourceLocation where{path.string()};
  if (const std::string problem = not_a_regular_file(path); !problem.empty())
    throw Error(where, fmt::format("{}; expected {}", problem, what));
  // O_NONBLOCK: should the path have become a FIFO since, opening it does not wait for a writer.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    throw Error(where, fmt::format("cannot read it: {}; expected {}", std::strerror(errno), what));
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw Error(where, fmt::format("cannot read it: {}; expected {}", std::strerror(e), what));
    }
    if (n == 0) break;
    text.append(buffer, size_t(n));
    if (text.size() > max_bytes) {
      ::close(fd);
      throw Error(where, fmt::format("over the {} limit; expected {}", size_text(max_bytes), what));
    }
  }
  ::close(fd);
  return text;
}

}  // namespace occam
