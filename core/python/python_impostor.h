#pragma once
// occam.capture and occam.Impostor: a scene's object captured through a registered camera, its
// images as NumPy views of the library's buffers, its camera's projection over arrays.
#include <map>
#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "experiment/run/stages.h"
#include "python_scene.h"

namespace occam::python {

struct PythonImpostor {
  std::shared_ptr<vk::Context> context;  // first: it outlives the capture's device buffers
  std::shared_ptr<PythonScene> scene;
  Keys keys;  // the scene's and the capture's
  Point point;
  std::unique_ptr<CaptureStage> capture;
  // The cube maps envmap answers from, by their plan key (made by the first envmap call).
  std::map<std::string, std::unique_ptr<EnvmapStage>> envmaps;
};

void bind_impostor(pybind11::module_& module);

}  // namespace occam::python
