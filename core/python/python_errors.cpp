#include "python_errors.h"

#include <string_view>

namespace occam::python {

namespace py = pybind11;

namespace {

constexpr std::string_view kKeywordPrefix = "keyword ";

// The key a planning message is located at ("keyword scene.eye: ..."), or "".
std::string key_of_message(std::string_view message) {
  if (!message.starts_with(kKeywordPrefix)) return "";
  message.remove_prefix(kKeywordPrefix.size());
  return std::string(message.substr(0, message.find(':')));
}

py::object text_or_none(const std::string& text) {
  return text.empty() ? py::none() : py::object(py::str(text));
}

}  // namespace

std::string suggested_name(std::string_view message) {
  constexpr std::string_view kAsk = "did you mean '";
  const size_t at = message.find(kAsk);
  if (at == std::string_view::npos) return "";
  const size_t begin = at + kAsk.size(), end = message.find('\'', begin);
  return end == std::string_view::npos ? "" : std::string(message.substr(begin, end - begin));
}

SourceLocation keyword_location(const std::string& key) {
  return SourceLocation{std::string(kKeywordPrefix) + key};
}

std::string keywords_location(const std::vector<std::string>& keys) {
  std::string text = keys.size() == 1 ? "keyword " : "keywords ";
  for (size_t i = 0; i < keys.size(); ++i) text += (i ? ", " : "") + keys[i];
  return text;
}

void bind_errors(py::module_& module) {
  static py::exception<Error> error_type(module, "Error");
  error_type.doc() =
      "A bad key, value, camera, method, mesh or descriptor. Attributes: key (the key it "
      "concerns), expected (the value expected there) and suggestion (the closest valid name), "
      "each None where the message names none.";
  // Class attributes: an occam.Error raised from Python code has them too.
  error_type.attr("key") = py::none();
  error_type.attr("expected") = py::none();
  error_type.attr("suggestion") = py::none();
  py::register_exception_translator([](std::exception_ptr p) {
    const auto raise = [](const std::string& message, const std::string& key,
                          const std::string& expected, const std::string& suggestion) {
      const py::object& type = error_type;
      py::object error = type(message);
      error.attr("key") = text_or_none(key);
      error.attr("expected") = text_or_none(expected);
      error.attr("suggestion") = text_or_none(suggestion);
      PyErr_SetObject(error_type.ptr(), error.ptr());
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const KeyProblem& e) {
      raise(e.what(), e.key(), e.expected(), e.suggestion());
    } catch (const Error& e) {
      raise(e.what(), key_of_message(e.what()), "", suggested_name(e.what()));
    }
  });
}

}  // namespace occam::python
