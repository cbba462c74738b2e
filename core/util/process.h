#pragma once
// Runs a program with arguments (no shell, so nothing needs quoting) and collects what it says.
#include <string>
#include <vector>

namespace occam {

struct ProcessResult {
  bool started = false;  // false: the program could not be executed (not installed)
  int status = -1;       // exit status, or 128 + signal
  std::string out, err;
};

ProcessResult run_process(const std::vector<std::string>& argv);

}  // namespace occam
