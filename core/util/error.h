#pragma once
// One error type for everything a user can get wrong: a descriptor, a mesh, a parameter, a flag.
// It carries where the bad value came from so the message can point at it.
#include <stdexcept>
#include <string>

namespace occam {

// Where a value came from: "file.toml:12", "--set impostor.resolution", "mesh.ply".
struct SourceLocation {
  std::string file;  // file path, or a flag name for command-line values
  int line = 0;      // 1-based; 0 when unknown or not from a file
  int column = 0;

  std::string str() const;
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
  Error(const SourceLocation& where, const std::string& message)
      : std::runtime_error(where.str() + ": " + message) {}
};

}  // namespace occam
