#pragma once
// Wall time on the steady clock, in the milliseconds every stage and kernel records.
#include <chrono>

namespace occam {

inline double milliseconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

}  // namespace occam
