#pragma once
// Equidistant fisheye, a test-only camera: straight rays from the eye, yet the images of straight
// edges are curves (the image radius grows with the angle off the axis, r = f theta, not with
// its tangent). Its flags are honest: linear_rays, and not lines_image_to_lines, so raster
// capture must subdivide it; that the capture's decision follows the images of lines and not the
// ray shape is what tests/raster_capture_test.cpp holds it to. It is not in the registry: the
// suites run it through tests/support/test_cameras.h.
//
// Stored depth: distance from the eye, monotone along every ray.
//
// Domain: distance in [near, far] and an angle off the axis of at most fov_deg / 2. The image
// circle of that angle spans the image height, so pixels outside it (the corners and the sides
// of a wide image) are holes: PixelRay::none.
#include <string_view>

#include "cameras/camera_hooks.h"
#include "cameras/frame_camera.h"

namespace occam {

template <typename T>
class FisheyeCamera final : public FrameCamera<T> {
 public:
  static constexpr std::string_view kName = "fisheye";
  static constexpr std::string_view kSummary =
      "equidistant fisheye (test only): straight rays, curved images of lines";
  static const ParamTable& parameters();
  // Placement: the sphere's silhouette, with its margin, fills the image circle.
  static void fit_to_object(const ObjectView& view, ParamSet& params);

  explicit FisheyeCamera(const ResolvedParams& params);

  std::string_view name() const override { return kName; }
  CameraCaps caps() const override {
    return {.linear_rays = true,
            .piecewise_linear_rays = true,
            .perspective_dda = false,
            .depth_is_w = false,
            .raster_capture = true,
            .lines_image_to_lines = false};
  }

  std::optional<ImagePoint<T>> project(const Vec3<T>& world) const override;
  std::optional<Vec3<T>> unproject(const Vec2<T>& pixel, T depth) const override;
  PixelRay<T> ray(const Vec2<T>& pixel) const override;
  std::optional<T> ray_speed(const Vec3<T>& world, const Vec3<T>& direction) const override;
  std::vector<std::byte> pack_std140() const override;

 private:
  using FrameCamera<T>::frame_;
  using FrameCamera<T>::width_;
  using FrameCamera<T>::height_;
  using FrameCamera<T>::near_;
  using FrameCamera<T>::far_;
  using FrameCamera<T>::in_depth_range;

  // The unit world direction of the pixel's ray; empty outside the image circle.
  std::optional<Vec3<T>> direction(const Vec2<T>& pixel) const;

  T focal_;      // pixels per radian off the axis
  T max_angle_;  // fov / 2, radians
  Vec2<T> centre_;
};

extern template class FisheyeCamera<float>;
extern template class FisheyeCamera<double>;

}  // namespace occam
