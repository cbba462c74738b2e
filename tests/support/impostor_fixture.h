#pragma once
// A scene of one mesh and its impostor captured exactly (by Embree, texel by texel), for the
// intersection tests.
#include <memory>
#include <string>

#include "groundtruth/embree_tracer.h"
#include "impostor/impostor.h"

namespace occam::testing {

inline Scene one_object(TriangleMesh mesh) {
  Scene scene;
  scene.objects.push_back({"object", std::move(mesh)});
  return scene;
}

inline ImpostorDescription exact_description(const std::string& camera, const Scene& scene,
                                             const glm::dvec3& eye, int resolution,
                                             const ParamSet& overrides) {
  ImpostorDescription d(camera, scene.bounding_sphere(), ImpostorPlacement::at(eye), resolution,
                        CapturePath::kExact);
  d.camera_params = overrides;
  return d;
}

// A scene of one mesh and its exact impostor from `eye`.
struct Fixture {
  Scene scene;
  std::unique_ptr<EmbreeTracer> tracer;
  Impostor impostor;

  Fixture(TriangleMesh mesh, const glm::dvec3& eye, int resolution,
          const std::string& camera = "pinhole", const ParamSet& overrides = {})
      : scene(one_object(std::move(mesh))),
        tracer(std::make_unique<EmbreeTracer>(scene)),
        impostor(capture_impostor(exact_description(camera, scene, eye, resolution, overrides),
                                  scene, {.tracer = tracer.get()})) {}
};

}  // namespace occam::testing
