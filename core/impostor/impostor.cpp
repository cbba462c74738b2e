#include "impostor/impostor.h"

#include <chrono>

#include <fmt/format.h>

#include "cameras/registry.h"
#include "capture/exact_capture.h"
#include "impostor/placement.h"
#include "util/error.h"
#include "util/stopwatch.h"

namespace occam {

ImpostorCameras place_impostor_cameras(const ImpostorDescription& d) {
  const CameraEntry& entry = find_camera(d.camera, d.camera_where);
  ImpostorCameras c;
  c.params = d.placement.eye ? place_camera_at(entry.name, *d.placement.eye, d.bounds, d.resolution,
                                               d.camera_params)
                             : place_camera(entry, d.bounds, d.placement.direction, d.resolution,
                                            d.placement.distance, d.camera_params);
  c.f = make_camera<float>(entry, c.params);
  c.d = make_camera<double>(entry, c.params);
  return c;
}

struct Impostor::Parts {
  Parts(ImpostorCameras c, ImpostorImage i, const BoundingSphere& search_bounds)
      : cameras(std::move(c)),
        image(std::move(i)),
        pyramid(image),
        target{image, pyramid, *cameras.f, search_bounds} {
    set_billboard_plane(target);
  }
  // Declared in the order they are built: the target refers to all three before it.
  ImpostorCameras cameras;
  ImpostorImage image;
  DepthPyramid pyramid;
  ImpostorTarget target;
};

namespace {

// The parts' invariants, checked before the pyramid is built over the image.
ImpostorImage checked(const ImpostorCameras& cameras, ImpostorImage image) {
  if (!cameras.f || !cameras.d) throw Error("an impostor needs its camera in float and double");
  const int w = cameras.f->width(), h = cameras.f->height();
  if (image.width != w || image.height != h || image.size() != size_t(w) * size_t(h))
    throw Error(fmt::format("an impostor image of {}x{} texels ({} stored) for a {}x{} camera '{}'",
                            image.width, image.height, image.size(), w, h, cameras.f->name()));
  return image;
}

}  // namespace

Impostor::Impostor(ImpostorCameras cameras, ImpostorImage image,
                   const BoundingSphere& search_bounds) {
  ImpostorImage owned = checked(cameras, std::move(image));
  parts_ = std::make_unique<const Parts>(std::move(cameras), std::move(owned), search_bounds);
}

Impostor::~Impostor() = default;
Impostor::Impostor(Impostor&&) noexcept = default;
Impostor& Impostor::operator=(Impostor&&) noexcept = default;

const Camera<float>& Impostor::camera_f() const {
  return *parts_->cameras.f;
}
const Camera<double>& Impostor::camera_d() const {
  return *parts_->cameras.d;
}
const ParamSet& Impostor::camera_params() const {
  return parts_->cameras.params;
}
const ImpostorImage& Impostor::image() const {
  return parts_->image;
}
const DepthPyramid& Impostor::pyramid() const {
  return parts_->pyramid;
}
const ImpostorTarget& Impostor::target() const {
  return parts_->target;
}

Impostor capture_impostor(const ImpostorDescription& d, const Scene& scene,
                          const CaptureTools& tools, CaptureTiming* timing) {
  ImpostorCameras cameras = place_impostor_cameras(d);
  ImpostorImage image;
  if (d.capture == CapturePath::kExact) {
    if (!tools.tracer) throw Error("an exact impostor capture needs an Embree tracer of the scene");
    const auto start = std::chrono::steady_clock::now();
    image = exact_capture(scene, *tools.tracer, *cameras.d);
    if (timing) {
      *timing = {};
      timing->wall_ms = milliseconds_since(start);
      timing->submit_ms = timing->wall_ms;  // no GPU: the trace is the capture
    }
  } else {
    if (!tools.context) throw Error("a raster impostor capture needs a Vulkan context");
    // Kernels are the model's (Camera::name()); a registered entry may wrap one under its name.
    const Camera<float>& camera = *cameras.f;
    RasterCapture raster(*tools.context, camera.name(), camera.width(), camera.height());
    raster.capture(scene, camera);  // the first draw pays the shader JIT
    image = raster.capture(scene, camera, timing);
  }
  return Impostor(std::move(cameras), std::move(image), d.bounds);
}

}  // namespace occam
