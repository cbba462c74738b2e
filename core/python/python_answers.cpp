#include "python_answers.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "experiment/run/point_compute.h"
#include "metrics/metrics_json.h"
#include "python_arrays.h"
#include "python_errors.h"

namespace occam::python {

namespace py = pybind11;

namespace {

std::string in_intersect(const std::string& name) {
  return "intersect." + name;
}

EnvmapStage* envmap_of(PythonImpostor& impostor, const Point& p) {
  auto& e = impostor.envmaps[p.envmap_key];
  if (!e) e = build_envmap_stage(*impostor.context, *impostor.scene->stage, p);
  return e.get();
}

const std::vector<RayOutcome>& outcomes_of(py::handle self) {
  return self.cast<const PythonAnswers&>().run.outcomes;
}

template <typename T>
py::array outcome_field(py::handle self, const T* (*field)(const RayOutcome&),
                        std::vector<py::ssize_t> inner = {}) {
  const auto& o = outcomes_of(self);
  return record_view(self, o.empty() ? nullptr : field(o[0]), o.size(), sizeof(RayOutcome),
                     std::move(inner));
}

// The answers' metrics, as the "metrics" of a point's metrics.json.
py::dict metrics(const std::shared_ptr<PythonScene>& scene, const std::shared_ptr<PythonRays>& rays,
                 const std::shared_ptr<PythonAnswers>& answers) {
  if (rays->scene != scene || answers->rays != rays)
    throw Error("metrics: the answers must be to these rays, and the rays of this scene");
  const Point& p = answers->point;
  if (!p.settings.metrics.ground_truth)
    throw KeyProblem("metrics: metrics.ground_truth is off, so there is no truth to score against",
                     "metrics.ground_truth", "true", "");
  nlohmann::json record;
  {
    const py::gil_scoped_release unlocked;
    auto& reference = rays->references[p.frames[0].key(StageId::kReference)];
    if (!reference) reference = build_reference_stage(*scene->stage, *rays->truth, p);
    const CaptureStage* capture = answers->envmap ? nullptr : answers->impostor->capture.get();
    record = to_json(score_run(p, *scene->stage, *rays->truth, *reference, answers->run, capture,
                               answers->envmap, FrameCosts{}));
  }
  return py::module_::import("json").attr("loads")(record.dump());
}

}  // namespace

std::shared_ptr<PythonAnswers> intersect(const std::shared_ptr<PythonImpostor>& impostor,
                                         const std::shared_ptr<PythonRays>& rays,
                                         const std::string& method, const std::string& device,
                                         const py::kwargs& knobs) {
  if (rays->scene != impostor->scene)
    throw Error("intersect: the rays are of another occam.Scene than the impostor");
  auto answers = std::make_shared<PythonAnswers>();
  answers->impostor = impostor;
  answers->rays = rays;
  Keys own;
  set_key(own, "intersect.method", py::str(method));
  set_key(own, "intersect.device", py::str(device));
  set_keywords(own, knobs, in_intersect);
  answers->point =
      plan_point(merged(merged(impostor->keys, rays->keys, "intersect"), own, "intersect"));
  const Point& p = answers->point;
  if (p.settings.intersect.method == Method::kSsr)
    throw Error(SourceLocation{"method"},
                "ssr searches the eye's own buffer, not an impostor; expected another method, or "
                "ssr through occam.run (a descriptor with intersect.method = \"ssr\")");
  const bool envmap = answers_from_cube(p.settings.intersect.method);
  if (!envmap)
    check_same_stage(p.capture_key, impostor->point.capture_key, "capture", "occam.capture", own);
  const py::gil_scoped_release unlocked;
  if (envmap) answers->envmap = envmap_of(*impostor, p);
  answers->run = run_method(p, *rays->truth, impostor->capture.get(), answers->envmap, nullptr);
  return answers;
}

void bind_answers(py::module_& m) {
  py::class_<PythonAnswers, std::shared_ptr<PythonAnswers>>(
      m, "Answers",
      "A search method's answers to rays, one per ray; the arrays are read-only views of the "
      "library's (t and position 0 where hit is False).")
      .def("__len__", [](const PythonAnswers& a) { return a.run.outcomes.size(); })
      .def("__repr__",
           [](const PythonAnswers& a) {
             size_t hits = 0;
             for (const RayOutcome& o : a.run.outcomes) hits += o.hit();
             return fmt::format("occam.Answers(method='{}', device='{}', {} of {} rays hit)",
                                method_name(a.point.settings.intersect.method),
                                a.point.text("intersect.device"), hits, a.run.outcomes.size());
           })
      .def_property_readonly("method",
                             [](const PythonAnswers& a) {
                               return std::string(method_name(a.point.settings.intersect.method));
                             })
      .def_property_readonly(
          "device", [](const PythonAnswers& a) { return a.point.text("intersect.device"); })
      .def_property_readonly(
          "time_ms", [](const PythonAnswers& a) { return a.run.time_ms; },
          "One call's time on the rays, by `timer` (milliseconds).")
      .def_property_readonly("timer", [](const PythonAnswers& a) { return a.run.timer; })
      .def_property_readonly(
          "t",
          [](py::object self) {
            return outcome_field<float>(self, [](const RayOutcome& o) { return &o.t; });
          },
          "(n,) float32: the hit distance along the unit ray direction.")
      .def_property_readonly(
          "position",
          [](py::object self) {
            return outcome_field<float>(self, [](const RayOutcome& o) { return &o.position.x; },
                                        {3});
          },
          "(n, 3) float32: the answer's world point.")
      .def_property_readonly(
          "texel",
          [](py::object self) {
            return outcome_field<uint32_t>(self, [](const RayOutcome& o) { return &o.texel; });
          },
          "(n,) uint32: the impostor texel of the hit.")
      .def_property_readonly(
          "end_reason",
          [](py::object self) {
            return outcome_field<uint32_t>(self, [](const RayOutcome& o) {
              return reinterpret_cast<const uint32_t*>(&o.reason);
            });
          },
          "(n,) uint32: why each ray's search ended, an index into occam.END_REASONS.")
      .def_property_readonly(
          "steps",
          [](py::object self) {
            return outcome_field<uint32_t>(self, [](const RayOutcome& o) { return &o.steps; });
          },
          "(n,) uint32: probes made.")
      .def_property_readonly(
          "cells",
          [](py::object self) {
            return outcome_field<uint32_t>(self, [](const RayOutcome& o) { return &o.cells; });
          },
          "(n,) uint32: texels and pyramid cells read.")
      .def_property_readonly(
          "hit",
          [](const PythonAnswers& a) {
            py::array_t<bool> hit(py::ssize_t(a.run.outcomes.size()));
            auto h = hit.mutable_unchecked<1>();
            for (size_t i = 0; i < a.run.outcomes.size(); ++i) h(i) = a.run.outcomes[i].hit();
            return hit;
          },
          "(n,) bool: the search accepted a hit.");

  m.def("metrics", &metrics, py::arg("scene").none(false), py::arg("rays").none(false),
        py::arg("answers").none(false),
        "The answers' metrics against the scene's exact hits and reference: the same dict as the "
        "'metrics' of a point's metrics.json (its timing is one call's).");
}

}  // namespace occam::python
