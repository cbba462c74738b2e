#include "io/atomic_file.h"

#include <fstream>

#include <fmt/format.h>
#include <unistd.h>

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
    std::ofstream out(temp, std::ios::binary);
    out.write(text.data(), std::streamsize(text.size()));
    out.close();
    if (!out) throw Error(SourceLocation{path.string()}, "cannot write file");
  });
}

}  // namespace occam
