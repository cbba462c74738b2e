#pragma once
// Measured values recorded beside the assertions (gtest --gtest_output=json keeps them), so notes
// can quote what a bound was measured against.
#include <cstdio>
#include <string>

namespace occam::testing {

inline std::string sci(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3e", x);
  return buffer;
}

}  // namespace occam::testing
