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
#include "cameras/frame_camera.h"
#include "params/param.h"
#include "shaders/device_dialect.h"
#include "shaders/device_interface.h"

namespace occam {
namespace device_math {

// The math the camera's kernels run (shaders/cameras/orthographic.glsl), over its block in T.
template <typename T>
struct OrthographicMath {
  OCCAM_DIALECT_TYPES(T)
  struct Block {
    OCCAM_ORTHOGRAPHIC_MEMBERS
  };
  Block cam{};
#undef OCCAM_CAMERA_GLSL  // the text's kernel guard: each camera's math includes its own text
#include "shaders/cameras/orthographic.glsl"
};

}  // namespace device_math

template <typename T>
class OrthographicCamera final : public FrameCamera<T> {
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
            .parallel_rays = true};
  }

  std::optional<ImagePoint<T>> project(const Vec3<T>& world) const override;
  std::optional<Vec3<T>> unproject(const Vec2<T>& pixel, T depth) const override;
  PixelRay<T> ray(const Vec2<T>& pixel) const override;
  std::optional<T> ray_speed(const Vec3<T>& world, const Vec3<T>& direction) const override;
  // One projective piece, with w = 1 (cam_project_in_piece in the camera's text).
  std::optional<ProjectivePoint<T>> project_in_piece(const Vec3<T>& world,
                                                     int piece) const override;
  bool depth_affine_in_w(int piece) const override { return math_.cam_depth_affine_in_w(piece); }
  std::vector<std::byte> pack_std140() const override;
  std::optional<glm::dmat4> world_to_ndc() const override;

  // The text its kernels run, over this camera's block in T (the CPU search calls it as
  // they do: intersect/kernel_search.h).
  const device_math::OrthographicMath<T>& math() const { return math_; }

 private:
  using FrameCamera<T>::frame_;
  using FrameCamera<T>::width_;
  using FrameCamera<T>::height_;
  using FrameCamera<T>::near_;
  using FrameCamera<T>::far_;
  using FrameCamera<T>::in_depth_range;

  Vec3<T> plane_point(const Vec2<T>& pixel) const;  // the pixel's ray at depth 0

  T pixels_per_unit_;
  // Mutable since the included text's functions, written in GLSL, cannot be const-qualified;
  // they only read the block.
  mutable device_math::OrthographicMath<T> math_;
};

extern template class OrthographicCamera<float>;
extern template class OrthographicCamera<double>;

}  // namespace occam
