#pragma once
// Raster capture on Vulkan: draws the scene through a camera's capture shaders
// (capture.vert.<camera> + capture.frag) into an ImpostorImage.
#include <memory>
#include <string>

#include "cameras/camera.h"
#include "capture/adaptive_subdivision.h"
#include "impostor/impostor_image.h"
#include "scene/scene.h"

namespace occam {
namespace vk {
class Context;
}

struct CaptureTiming {
  double submit_ms =
      0.0;               // steady clock around submit and fence wait: draw and copy to host memory
  double wall_ms = 0.0;  // upload + draw + readback, steady clock
  double subdivide_ms = 0.0;  // adaptive subdivision for non-linear cameras (inside wall_ms)
  size_t triangles_drawn = 0;
  size_t triangles_dropped = 0;    // see SubdivisionResult::dropped
  float max_edge_error_px = 0.0f;  // of the drawn triangles' edge midpoints
};

// How a camera of several projective pieces (a graph camera's frusta) is drawn: one instanced
// draw of every triangle through every piece, or one draw per piece of only the triangles its
// planes do not cull. Both write the same image. capture_bench measured the culled draws faster
// at every size tried on lavapipe (1.5x to 5.9x, 10k to 1M triangles, 256^2 and 1024^2), so they
// are the default.
enum class PieceDraws { kInstanced, kCulledPerPiece };

class RasterCapture {
 public:
  // Builds the pipeline for one camera model and image size.
  RasterCapture(const vk::Context& context, std::string_view camera_name, int width, int height);
  ~RasterCapture();
  RasterCapture(const RasterCapture&) = delete;
  RasterCapture& operator=(const RasterCapture&) = delete;

  // Throws if the camera is not the one the pipeline was built for or lacks raster capture.
  // Cameras whose images of lines are not lines (no CameraCaps::lines_image_to_lines) get their
  // triangles subdivided first, so that linear rasterization between projected vertices stays
  // within max_error_px of the true image. A scene none of whose triangles is left in the
  // camera's domain gives an empty impostor, its triangles counted in timing->triangles_dropped.
  ImpostorImage capture(const Scene& scene, const Camera<float>& camera,
                        CaptureTiming* timing = nullptr,
                        PieceDraws piece_draws = PieceDraws::kCulledPerPiece,
                        float max_error_px = SubdivisionOptions{}.max_error_px);

  // Depth peeling: per texel the nearest surface farther than the one `layer` holds, `layer`
  // being a capture of the same scene through the same camera (empty where `layer` is). Peeling
  // the result again gives the layer after it.
  ImpostorImage capture_behind(const Scene& scene, const Camera<float>& camera,
                               const ImpostorImage& layer, CaptureTiming* timing = nullptr);

 private:
  ImpostorImage draw(const Scene& scene, const Camera<float>& camera, CaptureTiming* timing,
                     PieceDraws piece_draws, float max_error_px, const ImpostorImage* behind);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace occam
