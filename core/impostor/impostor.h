#pragma once
// One impostor, owning everything a search over it reads: its camera in float (what the search
// and the Vulkan kernels run) and in double (the exact capture and the precision twin), the
// captured image, its depth pyramid, and the ImpostorTarget view over them with the bounds rays
// are clipped to and the billboard plane. capture_impostor builds one from an
// ImpostorDescription; a caller that fills the image itself (refract/glass_face_map.h) places
// the cameras with place_impostor_cameras and hands the image over.
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "cameras/camera.h"
#include "capture/raster_capture.h"
#include "impostor/depth_pyramid.h"
#include "impostor/impostor_image.h"
#include "intersect/impostor_target.h"
#include "math/bounds.h"
#include "params/param.h"
#include "scene/scene.h"

namespace occam {
namespace vk {
class Context;
}
class EmbreeTracer;

enum class CapturePath {
  kRaster,  // drawn on Vulkan through the camera's capture shaders (capture/raster_capture.h)
  kExact,   // each texel's ray traced by Embree (capture/exact_capture.h)
};

// Where the impostor camera stands, aimed at the object's centre and fitted to its bounds
// (impostor/placement.h): at a point (a reflector's centre), or `distance` bounding radii from the
// centre along a direction.
struct ImpostorPlacement {
  static ImpostorPlacement at(const glm::dvec3& eye) { return {eye}; }
  static ImpostorPlacement toward(const glm::dvec3& direction, double distance = 3.0) {
    return {std::nullopt, direction, distance};
  }
  std::optional<glm::dvec3> eye;
  glm::dvec3 direction{0, 0, 1};
  double distance = 3.0;
};

// Everything an impostor is made from, resolved.
struct ImpostorDescription {
  ImpostorDescription(std::string camera_name, const BoundingSphere& object_bounds,
                      const ImpostorPlacement& where, int texels,
                      CapturePath path = CapturePath::kRaster)
      : camera(std::move(camera_name)),
        bounds(object_bounds),
        placement(where),
        resolution(texels),
        capture(path) {}

  std::string camera;  // a registered camera (cameras/registry.h)
  // The object's bounds: the camera is fitted to them, the search clips rays to them.
  BoundingSphere bounds;
  ImpostorPlacement placement;
  int resolution;  // texels a side, as placed (camera_params may set width and height)
  CapturePath capture;
  ParamSet camera_params;  // placement reads its placement keys, then sets all over its values
  SourceLocation camera_where{"camera"};  // where the camera's name was given, for errors
};

// A description's camera in both precisions, made from one parameter set: the placement's, with
// the description's camera_params over it.
struct ImpostorCameras {
  ParamSet params;
  std::unique_ptr<Camera<float>> f;
  std::unique_ptr<Camera<double>> d;
};
ImpostorCameras place_impostor_cameras(const ImpostorDescription& description);

class Impostor {
 public:
  // Takes `image`, captured through `cameras` (its size theirs), and builds its pyramid; the
  // search clips rays to `search_bounds`.
  Impostor(ImpostorCameras cameras, ImpostorImage image, const BoundingSphere& search_bounds);
  ~Impostor();
  // Moving keeps every reference into the impostor (its target's, a GpuIntersector's) valid: the
  // parts stay where they are. A moved-from impostor may only be destroyed or assigned to.
  Impostor(Impostor&&) noexcept;
  Impostor& operator=(Impostor&&) noexcept;

  const Camera<float>& camera_f() const;
  const Camera<double>& camera_d() const;
  const ParamSet& camera_params() const;  // what both cameras were made from
  const ImpostorImage& image() const;
  const DepthPyramid& pyramid() const;
  // What the search methods read (intersect/cpu_intersect.h, intersect/gpu_intersect.h).
  const ImpostorTarget& target() const;

 private:
  struct Parts;
  std::unique_ptr<const Parts> parts_;
};

// The tools a capture path needs: a Vulkan context to raster, Embree over the same scene to trace.
struct CaptureTools {
  const vk::Context* context = nullptr;
  const EmbreeTracer* tracer = nullptr;
};

// Places the description's cameras and captures `scene` through them. A raster capture draws
// twice and times the second draw (the first pays the shader JIT); an exact one times the trace,
// which is its whole cost (timing->submit_ms = wall_ms).
Impostor capture_impostor(const ImpostorDescription& description, const Scene& scene,
                          const CaptureTools& tools, CaptureTiming* timing = nullptr);

}  // namespace occam
