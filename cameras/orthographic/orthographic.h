#pragma once
// Orthographic camera: parallel rays along the viewing direction, one per pixel, starting on the
// image plane through `position`.
//
// Stored depth: distance along the viewing direction from that plane. It equals distance along
// the ray (the rays are unit speed in depth), is linear everywhere, and is monotone along rays.
//
// Domain: near <= depth <= far; near may be 0, since no divide by depth happens.
#include <string_view>

#include "cameras/camera_hooks.h"
#include "cameras/text_camera.h"
#include "params/param.h"
#include "shaders/device_dialect.h"
#include "shaders/device_interface.h"

namespace occam {
namespace device_math {

// The math the camera's kernels run (shaders/cameras/orthographic.glsl), over its block in T.
template <typename T>
struct OrthographicMath {
  OCCAM_DIALECT_TYPES(T)
  OCCAM_BLOCK(OrthographicBlock, OCCAM_ORTHOGRAPHIC_MEMBERS);
  OrthographicBlock cam{};
#undef OCCAM_CAMERA_GLSL  // the text's kernel guard: each camera's math includes its own text
#include "shaders/cameras/orthographic.glsl"
};

}  // namespace device_math

template <typename T>
class OrthographicCamera final : public TextCamera<T, device_math::OrthographicMath> {
 public:
  static constexpr std::string_view kName = "orthographic";
  static constexpr std::string_view kSummary =
      "parallel projection: straight parallel rays, depth along the view axis";
  static const ParamTable& parameters();
  // Placement: an image height that holds the sphere, with its margin.
  static void fit_to_object(const ObjectView& view, ParamSet& params) {
    params.set("view_height", 2.0 * view.margin * view.sphere.radius);
  }

  explicit OrthographicCamera(const ResolvedParams& params);

  std::string_view name() const override { return kName; }
  CameraCaps caps() const override {
    return {.linear_rays = true,
            .piecewise_linear_rays = true,
            .perspective_dda = true,
            .raster_capture = true,
            .lines_image_to_lines = true,
            .orthographic_axis = true};
  }

  PixelRay<T> ray(const Vec2<T>& pixel) const override;
  std::optional<glm::dmat4> world_to_ndc() const override;

 private:
  using TextCamera<T, device_math::OrthographicMath>::math_;
  using FrameCamera<T>::frame_;
  using FrameCamera<T>::width_;
  using FrameCamera<T>::height_;
  using FrameCamera<T>::near_;
  using FrameCamera<T>::far_;

  Vec3<T> plane_point(const Vec2<T>& pixel) const;  // the pixel's ray at depth 0

  T pixels_per_unit_;
};

extern template class OrthographicCamera<float>;
extern template class OrthographicCamera<double>;

}  // namespace occam
