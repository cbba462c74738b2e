#pragma once
// Atomic file replacement: write beside the target, then rename over it. Readers and a later
// rerun see either the old file or the whole new one, never a torn write.
#include <filesystem>
#include <functional>
#include <string_view>

namespace occam {

void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& temp)>& write);
void write_text_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace occam
