#pragma once
// occam.run: an experiment descriptor's sweep, run from Python.
#include <pybind11/pybind11.h>

namespace occam::python {

void bind_run(pybind11::module_& module);

}  // namespace occam::python
