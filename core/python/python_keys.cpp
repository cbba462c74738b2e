#include "python_keys.h"

#include <algorithm>

#include <fmt/format.h>
#include <pybind11/numpy.h>

#include "cameras/registry.h"
#include "experiment/spec/descriptor.h"
#include "experiment/spec/schema.h"
#include "python_errors.h"
#include "util/suggest.h"

namespace occam::python {

namespace py = pybind11;

namespace {

// What `key` expects, and the closest valid name to what was given.
struct Expectation {
  std::string expected, suggestion;
};

Expectation expectation_in(const ParamTable& table, const std::string& section,
                           const std::string& name, const ParamValue& value) {
  const ParamSpec* spec = table.find(name);
  if (!spec) {
    const std::vector<std::string> names = table.names();
    return {fmt::format("a key of [{}]: {}", section, join(names, ", ")),
            closest_name(name, names)};
  }
  const auto* text = std::get_if<std::string>(&value);
  return {spec->expected(),
          text && !spec->choices.empty() ? closest_name(*text, spec->choices) : ""};
}

Expectation expectation_of(const std::string& key, const ParamValue& value) {
  if (const SchemaSection* s = section_of_key(key))
    return expectation_in(s->table, s->name, key.substr(s->name.size() + 1), value);
  const size_t dot = key.find('.');
  const std::string section = key.substr(0, dot);
  for (const CameraEntry& e : camera_registry())
    if (e.name == section && dot != std::string::npos)
      return expectation_in(e.parameters(), section, key.substr(dot + 1), value);
  std::vector<std::string> sections = schema_section_names();
  for (const std::string& camera : camera_names()) sections.push_back(camera);
  return {"section.key, the section one of: " + join(sections, ", "),
          closest_name(section, sections)};
}

bool is_numpy_bool(py::handle value) {
  static const py::object numpy_bool = py::module_::import("numpy").attr("bool_");
  return py::isinstance(value, numpy_bool);
}

// Three numbers from a sequence or an array of three, or nothing.
std::optional<glm::dvec3> vec3_of(py::handle value) {
  if (py::isinstance<py::str>(value) || !PySequence_Check(value.ptr())) return std::nullopt;
  const auto items = py::reinterpret_borrow<py::sequence>(value);
  if (items.size() != 3) return std::nullopt;
  glm::dvec3 v;
  for (int i = 0; i < 3; ++i) {
    const py::object item = items[size_t(i)];
    if (py::isinstance<py::bool_>(item) || is_numpy_bool(item) || !PyNumber_Check(item.ptr()))
      return std::nullopt;
    v[i] = py::float_(item).cast<double>();
  }
  return v;
}

std::optional<ParamValue> param_value_of(py::handle value) {
  if (py::isinstance<py::array>(value)) {  // a NumPy scalar of 0 dimensions, or three numbers
    const auto array = py::reinterpret_borrow<py::array>(value);
    if (array.ndim() == 0) return param_value_of(array.attr("item")());
    const std::optional<glm::dvec3> v = vec3_of(array.attr("tolist")());
    return v ? std::optional<ParamValue>(*v) : std::nullopt;
  }
  if (py::isinstance<py::bool_>(value) || is_numpy_bool(value))
    return ParamValue(bool(PyObject_IsTrue(value.ptr())));
  if (py::isinstance<py::str>(value)) return ParamValue(value.cast<std::string>());
  if (PyIndex_Check(value.ptr())) {
    const long long v =
        PyLong_AsLongLong(py::int_(py::reinterpret_borrow<py::object>(value)).ptr());
    if (v == -1 && PyErr_Occurred()) {  // past the range of an integer key
      PyErr_Clear();
      return std::nullopt;
    }
    return ParamValue(int64_t(v));
  }
  if (PyFloat_Check(value.ptr()) ||
      (PyNumber_Check(value.ptr()) && py::hasattr(value, "__float__")))
    return ParamValue(py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>());
  if (auto v = vec3_of(value)) return ParamValue(*v);
  return std::nullopt;
}

}  // namespace

std::string key_text(py::handle key) {
  if (!py::isinstance<py::str>(key))
    throw KeyProblem("key " + py::repr(key).cast<std::string>() +
                         ": expected a string, a descriptor key such as 'impostor.resolution'",
                     py::repr(key).cast<std::string>(), "a string", "");
  return key.cast<std::string>();
}

void set_key(Keys& keys, const std::string& given, py::handle value) {
  const std::string key = canonical_key(given);
  const std::optional<ParamValue> v = param_value_of(value);
  if (!v)
    throw KeyProblem(fmt::format("{}: {} is not a bool, integer, number, string or three numbers",
                                 keyword_location(key).str(), py::repr(value).cast<std::string>()),
                     key, expectation_of(key, ParamValue(false)).expected, "");
  try {
    keys[key] = check_key(key, *v, keyword_location(key));
  } catch (const Error& e) {
    const Expectation x = expectation_of(key, *v);
    throw KeyProblem(e.what(), key, x.expected,
                     x.suggestion.empty() ? suggested_name(e.what()) : x.suggestion);
  }
}

void set_keywords(Keys& keys, const py::kwargs& kwargs,
                  const std::function<std::string(const std::string&)>& place) {
  for (const auto& [name, value] : kwargs) {
    const std::string text = key_text(name);
    set_key(keys, text.find('.') == std::string::npos ? place(text) : text, value);
  }
}

Keys merged(const Keys& base, const Keys& over, const std::string& what) {
  Keys out = base;
  for (const auto& [key, value] : over) {
    const auto it = out.find(key);
    if (it != out.end() && it->second != value)
      throw KeyProblem(fmt::format("{}: {} is {} already; {} cannot change it to {}",
                                   keyword_location(key).str(), key, to_string(it->second), what,
                                   to_string(value)),
                       key, to_string(it->second), "");
    out[key] = value;
  }
  return out;
}

Point plan_point(const Keys& keys) {
  static PlannedObjects objects;  // planning loads each object once per process
  Descriptor d;
  d.file = "<python>";
  d.name = "python";
  for (const auto& [key, value] : keys) d.base[key] = LocatedValue{value, keyword_location(key)};
  Plan plan = make_plan(d, PlanOptions{.objects = &objects});
  if (plan.points.size() != 1)
    throw Error(fmt::format("the keys plan {} points, not one", plan.points.size()));
  return std::move(plan.points.front());
}

py::object value_object(const ParamValue& value) {
  return std::visit(
      [](const auto& v) -> py::object {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, glm::dvec3>)
          return py::make_tuple(v.x, v.y, v.z);
        else
          return py::cast(v);
      },
      value);
}

py::dict keys_dict(const Keys& keys) {
  py::dict out;
  for (const auto& [key, value] : keys) out[py::str(key)] = value_object(value);
  return out;
}

}  // namespace occam::python
