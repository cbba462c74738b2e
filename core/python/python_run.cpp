// occam.run: a descriptor's sweep, as `occam run` runs it, with progress reported to Python and
// Ctrl-C stopping it between points (the tables then hold the points done, and a rerun resumes).
#include <optional>

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "experiment/run/runner.h"
#include "experiment/spec/descriptor.h"
#include "python_errors.h"
#include "python_keys.h"
#include "python_run.h"

namespace occam::python {

namespace py = pybind11;

namespace {

py::dict run(const std::string& descriptor, const std::string& results, const py::dict& set,
             bool force, const py::object& progress) {
  Descriptor d = read_descriptor(descriptor);
  for (const auto& [name, value] : set) {
    Keys checked;
    const std::string key = key_text(name);
    set_key(checked, key, value);
    for (const auto& [k, v] : checked) apply_override(d, k, v, keyword_location(k));
  }
  const Plan plan = make_plan(d);
  RunOptions options;
  options.results_root = results;
  options.force = force;
  options.print_progress = false;  // Python reports it: `progress` or a tqdm bar
  bool interrupted = false;
  std::optional<py::error_already_set> callback_error;
  options.progress = [&](size_t done, size_t total) {
    const py::gil_scoped_acquire locked;
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();
      interrupted = true;
      return false;
    }
    if (progress.is_none()) return true;
    try {
      progress(done, total);
    } catch (py::error_already_set& e) {
      callback_error = std::move(e);
      return false;
    }
    return true;
  };
  RunSummary summary;
  {
    const py::gil_scoped_release unlocked;
    summary = run_experiment(d, plan, options);
  }
  if (callback_error) throw std::move(*callback_error);
  if (interrupted) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  py::dict out;
  out["points"] = summary.points;
  out["computed"] = summary.computed;
  out["skipped"] = summary.skipped;
  out["failed"] = summary.failed;
  out["dir"] = summary.dir.string();
  return out;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("run", &run, py::arg("descriptor"), py::arg("results") = "results",
        py::arg("set") = py::dict(), py::arg("force") = false, py::arg("progress") = py::none(),
        "Runs an experiment descriptor's sweep into results/<experiment>, as `occam run` does: "
        "`set` overrides keys ({'impostor.resolution': 128}); `progress(done, total)` is called "
        "after each point. Ctrl-C stops the run after the point being computed, with the tables "
        "written for the points done, and raises KeyboardInterrupt.");
}

}  // namespace occam::python
