#pragma once
// occam.Error: what the library's occam::Error says, raised in Python with the key it concerns,
// the value expected there and a suggestion, each None where the message has none.
#include <string>
#include <string_view>
#include <vector>

#include <pybind11/pybind11.h>

#include "util/error.h"

namespace occam::python {

// A bad key or value given from Python: the message as the descriptor's checks word it, and its
// parts for the caller's program.
class KeyProblem : public Error {
 public:
  KeyProblem(const std::string& message, std::string key, std::string expected,
             std::string suggestion)
      : Error(message),
        key_(std::move(key)),
        expected_(std::move(expected)),
        suggestion_(std::move(suggestion)) {}
  const std::string& key() const { return key_; }
  const std::string& expected() const { return expected_; }
  const std::string& suggestion() const { return suggestion_; }

 private:
  std::string key_, expected_, suggestion_;
};

// Where a key given from Python is located in messages: "keyword impostor.resolution".
SourceLocation keyword_location(const std::string& key);
// Where several keys given together are located: "keywords a, b".
std::string keywords_location(const std::vector<std::string>& keys);

// The name a message suggests (" (did you mean 'x'?)", util/suggest.h): "x", or "".
std::string suggested_name(std::string_view message);

// Defines occam.Error in `module` and translates occam::Error (and KeyProblem) into it.
void bind_errors(pybind11::module_& module);

}  // namespace occam::python
