#pragma once
// Equidistant fisheye, a test-only camera: straight rays from the eye, yet the images of straight
// edges are curves (the image radius grows with the angle off the axis, r = f theta, not with
// its tangent). Its flags are honest: linear_rays, and not lines_image_to_lines, so raster
// capture must subdivide it; that the capture's decision follows the images of lines and not the
// ray shape is what tests/raster_capture_test.cpp holds it to. It is not in the registry: the
// suites run it through tests/support/test_cameras.h.
//
// It is also the smallest whole camera: this header (parameters, placement, capabilities, the
// pixel ray) and its math and block, written once in tests/shaders/cameras/fisheye.glsl; its
// base, TextCamera, answers the contract from that text (docs/adding-a-camera.md).
//
// Stored depth: distance from the eye, monotone along every ray.
//
// Domain: distance in [near, far] and an angle off the axis of at most fov_deg / 2. The image
// circle of that angle spans the image height, so pixels outside it (the corners and the sides
// of a wide image) are holes: PixelRay::none.
#include <cmath>
#include <numbers>
#include <string_view>

#include "cameras/camera_hooks.h"
#include "cameras/text_camera.h"
#include "shaders/device_dialect.h"

namespace occam {
namespace device_math {

template <typename T>
struct FisheyeMath {
  OCCAM_DIALECT_TYPES(T)
#undef OCCAM_CAMERA_GLSL  // the text's kernel guard: each camera's math includes its own text
#include "shaders/cameras/fisheye.glsl"
};

}  // namespace device_math

template <typename T>
class FisheyeCamera final : public TextCamera<T, device_math::FisheyeMath> {
 public:
  static constexpr std::string_view kName = "fisheye";
  static constexpr std::string_view kSummary =
      "equidistant fisheye (test only): straight rays, curved images of lines";

  static const ParamTable& parameters() {
    static const ParamTable table = [] {
      std::vector<ParamSpec> specs = view_frame_specs();
      specs.push_back({.name = "fov_deg",
                       .type = ParamType::kFloat,
                       .default_value = 180.0,
                       .doc = "field of view across the image circle, whose diameter is the height",
                       .min = 0.0,
                       .max = 180.0,
                       .min_open = true});
      for (ParamSpec& s : image_specs(0.01, 0.0, true)) specs.push_back(std::move(s));
      return ParamTable(std::move(specs));
    }();
    return table;
  }

  // Placement: the sphere's silhouette, with its margin, fills the image circle.
  static void fit_to_object(const ObjectView& view, ParamSet& params) {
    params.set("fov_deg", 2.0 * view.half_angle() * 180.0 / std::numbers::pi);
  }

  explicit FisheyeCamera(const ResolvedParams& p) : TextCamera<T, device_math::FisheyeMath>(p) {
    const double half = 0.5 * p.get_float("fov_deg") * std::numbers::pi / 180.0;
    using vec4 = glm::vec<4, T>;
    this->write_frame_members(math_.cam);
    math_.cam.lens = vec4(T(0.5 * height_ / half), T(half), T(0.5 * width_), T(0.5 * height_));
    math_.cam.image = vec4(T(width_), T(height_), T(0), T(0));
  }

  std::string_view name() const override { return kName; }
  CameraCaps caps() const override {
    return {.linear_rays = true,
            .piecewise_linear_rays = true,
            .perspective_dda = false,
            .depth_is_w = false,
            .raster_capture = true,
            .lines_image_to_lines = false};
  }

  PixelRay<T> ray(const Vec2<T>& pixel) const override {
    Vec3<T> d;
    if (!is_finite(pixel) || !math_.fisheye_direction(pixel, d))
      return PixelRay<T>::none(near_, far_);  // outside the image circle
    PixelRay<T> r;
    r.depth_begin = near_;
    r.depth_end = far_;
    r.segments[0] = {frame_.eye, d, near_, far_};
    r.segment_count = 1;
    return r;
  }

 private:
  using TextCamera<T, device_math::FisheyeMath>::math_;
  using FrameCamera<T>::frame_;
  using FrameCamera<T>::width_;
  using FrameCamera<T>::height_;
  using FrameCamera<T>::near_;
  using FrameCamera<T>::far_;
};

}  // namespace occam
