#pragma once
// Impostor.intersect, occam.Answers and occam.metrics: a search method's answers to a scene's
// rays, and their metrics as metrics.json records them.
#include <memory>

#include <pybind11/pybind11.h>

#include "python_impostor.h"

namespace occam::python {

struct PythonAnswers {
  std::shared_ptr<PythonImpostor> impostor;
  std::shared_ptr<PythonRays> rays;
  Point point;  // the impostor's, the rays' and the method's keys
  MethodRun run;
  EnvmapStage* envmap = nullptr;  // envmap's answers: the cube map (in impostor->envmaps)
};

std::shared_ptr<PythonAnswers> intersect(const std::shared_ptr<PythonImpostor>& impostor,
                                         const std::shared_ptr<PythonRays>& rays,
                                         const std::string& method, const std::string& device,
                                         const pybind11::kwargs& knobs);

void bind_answers(pybind11::module_& module);

}  // namespace occam::python
