#pragma once
// What every fuzz target shares: the input as text, and the one outcome allowed besides success,
// an occam::Error (a located message). Anything else (a crash, a sanitizer report, another
// exception type) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "util/error.h"

namespace occam::fuzz {

inline std::string as_text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

template <typename F>
int expect_success_or_error(F&& f) {
  try {
    f();
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace occam::fuzz
