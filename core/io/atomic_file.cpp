#include "io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "util/error.h"

namespace occam {

void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path&)>& write) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  // Keep the extension last: some writers (OpenEXR, libpng) do not care, but tools that sniff do.
  // Host and pid: shards on several nodes of a shared file system may write the same file.
  char host[256] = "";
  ::gethostname(host, sizeof host - 1);
  std::filesystem::path temp = path;
  temp.replace_filename(fmt::format(".{}.{}.{}.tmp{}", path.stem().string(), host, ::getpid(),
                                    path.extension().string()));
  try {
    write(temp);
    std::filesystem::rename(temp, path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw;
  }
}

void write_text_atomically(const std::filesystem::path& path, std::string_view text) {
  write_atomically(path, [&](const std::filesystem::path& temp) {
    // POSIX calls, so that a read-only folder or a full disk is reported with its reason.
    const auto fail = [&](int error) {
      throw Error(SourceLocation{path.string()},
                  fmt::format("cannot write file: {}", std::strerror(error)));
    };
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) fail(errno);
    for (size_t done = 0; done < text.size();) {
      const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        const int error = errno;
        ::close(fd);
        fail(error);
      }
      done += size_t(n);
    }
    if (::close(fd) != 0) fail(errno);  // NFS may report a full disk only here
  });
}

}  // namespace occam
