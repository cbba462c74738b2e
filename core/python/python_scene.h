#pragma once
// occam.Scene and occam.Rays: a scene planned from descriptor keys, with its object traced by
// Embree, and the secondary rays of its eye with their exact hits.
#include <map>
#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "experiment/run/stages.h"
#include "python_keys.h"

namespace occam::vk {
class Context;
}

namespace occam::python {

// The Vulkan context every object made from Python shares while any of them lives.
std::shared_ptr<vk::Context> shared_context();
// The Vulkan validation messages of every context it made (OCCAM_VALIDATION=1 turns them on).
size_t vulkan_messages();

struct PythonScene {
  Keys keys;
  Point point;
  std::unique_ptr<SceneStage> stage;
};

struct PythonRays {
  std::shared_ptr<PythonScene> scene;
  Keys keys;  // the scene's and the rays' own
  Point point;
  std::unique_ptr<TruthStage> truth;
  // The scene's reference for these rays, by its plan key (built by the first metrics call).
  std::map<std::string, std::unique_ptr<ReferenceSet>> references;
};

// A KeyProblem naming the `given` keys unless the stage key `planned` is `owned`, the key of the
// stage `owner` made: keys that would change what `owner` made belong on it.
void check_same_stage(const std::string& planned, const std::string& owned,
                      const std::string& stage, const std::string& owner, const Keys& given);

void bind_scene(pybind11::module_& module);

}  // namespace occam::python
