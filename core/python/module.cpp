// The compiled part of the Python package `occam` (core/python/occam/__init__.py re-exports it):
// the camera registry and the method table, and the bindings of python_*.h.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "cameras/registry.h"
#include "experiment/spec/point_settings.h"
#include "intersect/intersect_params.h"
#include "intersect/method.h"
#include "python_answers.h"
#include "python_errors.h"
#include "python_impostor.h"
#include "python_keys.h"
#include "python_run.h"
#include "python_scene.h"

namespace occam::python {

namespace py = pybind11;

namespace {

py::list parameter_rows(const std::vector<ParamSpec>& specs) {
  py::list rows;
  for (const ParamSpec& s : specs) {
    py::dict row;
    row["name"] = s.name;
    row["type"] = type_name(s.type);
    row["default"] = value_object(s.default_value);
    row["expected"] = s.expected();
    row["doc"] = s.doc;
    rows.append(row);
  }
  return rows;
}

py::list cameras() {
  py::list names;
  for (const std::string& name : camera_names()) names.append(name);
  return names;
}

py::dict describe(const std::string& camera) {
  const CameraEntry& e = find_camera(camera, keyword_location("camera"));
  py::dict out;
  out["name"] = std::string(e.name);
  out["summary"] = std::string(e.summary);
  out["parameters"] = parameter_rows(e.parameters().specs());
  return out;
}

py::list methods() {
  py::list out;
  for (Method m : kAllMethods) {
    py::dict row;
    row["name"] = std::string(method_name(m));
    row["description"] = std::string(method_description(m));
    std::vector<ParamSpec> knobs;
    for (const IntersectKnob& k : knobs_read_by(m)) knobs.push_back(knob_spec(k));
    for (ParamSpec& key : cube_probe_specs_read_by(m)) knobs.push_back(std::move(key));
    row["knobs"] = parameter_rows(knobs);
    out.append(row);
  }
  return out;
}

}  // namespace

}  // namespace occam::python

PYBIND11_MODULE(_occam, m) {
  using namespace occam::python;
  m.doc() = "occam: depth impostors captured by pinhole and non-pinhole cameras (docs/python.md).";
  bind_errors(m);
  m.def("cameras", &cameras, "The registered cameras' names.");
  m.def("describe", &describe, py::arg("camera"),
        "A camera's summary and parameter table: name, type, default, expected values, doc.");
  m.def("vulkan_messages", &vulkan_messages,
        "How many Vulkan validation messages the module's contexts received (with "
        "OCCAM_VALIDATION=1; each is printed on stderr as it comes).");
  m.def("methods", &methods, "The search methods: name, description and the knobs each reads.");
  py::list reasons;
  for (int r = 0; r < occam::kEndReasonCount; ++r)
    reasons.append(std::string(occam::end_reason_name(occam::EndReason(r))));
  m.attr("END_REASONS") = reasons;
  bind_scene(m);
  bind_impostor(m);
  bind_answers(m);
  bind_run(m);
}
