#pragma once
// A walk over an EXR file's header before OpenEXR reads it. OpenEXR 3.1 (Debian 12) allocates
// from what a header claims before it reads a pixel: an attribute's value at its stated size (a
// 2 KiB file can claim a 2 GiB string), and line buffers and offset tables for the data window
// (found by tests/fuzz/exr_fuzz.cpp). Both are checked here first, on a walk that reads each
// value as OpenEXR does, so a value that does not fill its stated size is refused rather than
// followed out of step.
#include <cstdint>
#include <filesystem>

namespace occam {

// Throws occam::Error naming the file when an attribute of the header (of every part, for a
// multi-part file) claims more bytes than the file has left, or when the first part's data
// window and channels are empty or hold more than `max_values` values. A file that is not an
// EXR file, or whose header ends early, is left to OpenEXR to report.
void check_exr_header(const std::filesystem::path& path, int64_t max_values);

// The value limit alone, for a data window of `width` x `height` pixels and `channels` channels.
void check_exr_values(const std::filesystem::path& path, int64_t width, int64_t height,
                      int64_t channels, int64_t max_values);

}  // namespace occam
