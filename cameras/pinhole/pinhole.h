#pragma once
// Planar pinhole camera (PPC).
//
// Rays are straight lines from the eye through each pixel; the image of a world line is a line,
// so every intersection method works on it, DDA included.
//
// Stored depth: z, the distance along the optical axis (the lab PPC's q2), not the distance along
// the ray. Why z: a plane's z is linear in barycentrics and 1/z is linear in the image, so raster
// capture interpolates it exactly and DDA marches it perspective-correctly; the SPOC's depth ramp
// is defined on the same z; and z is monotone along every pixel ray, which the contract needs.
// Distance along the ray is z times the ray's length per unit z (see RaySegment::per_depth).
//
// Domain: points with near <= z <= far. Points behind the eye, or closer than near (w -> 0), have
// no projection, which keeps the projective divide away from zero.
#include <string_view>

#include "cameras/camera_hooks.h"
#include "cameras/pinhole/pinhole_math.h"
#include "cameras/text_camera.h"
#include "params/param.h"

namespace occam {

template <typename T>
class PinholeCamera final : public TextCamera<T, device_math::PinholeCameraMath> {
 public:
  static constexpr std::string_view kName = "pinhole";
  static constexpr std::string_view kSummary =
      "planar pinhole: straight rays, depth = z along the optical axis";
  // Its table: reference_specs() and the placement keys (placement_specs, camera_hooks.h), so
  // the impostor pinhole's distance and field of view can be tuned as other cameras' keys are.
  static const ParamTable& parameters();
  // The lens, frame and image keys alone: what cameras built on a reference pinhole (SPOC,
  // graph) copy, whose placement stays at the impostor centre.
  static std::vector<ParamSpec> reference_specs();
  // Placement: the field of view that holds the sphere's silhouette, with its margin.
  static void fit_to_object(const ObjectView& view, ParamSet& params);

  explicit PinholeCamera(const ResolvedParams& params, double focal_scale = 1.0);

  std::string_view name() const override { return kName; }
  CameraCaps caps() const override {
    return {.linear_rays = true,
            .piecewise_linear_rays = true,
            .perspective_dda = true,
            .depth_is_w = true,
            .raster_capture = true,
            .lines_image_to_lines = true};
  }

  PixelRay<T> ray(const Vec2<T>& pixel) const override;
  std::optional<glm::dmat4> world_to_ndc() const override;

  T fx() const { return fx_; }
  T fy() const { return fy_; }
  T cx() const { return cx_; }
  T cy() const { return cy_; }

  // Writes the pinhole's members (OCCAM_PINHOLE_MEMBERS) of `block`: a device::PinholeBlock, the
  // block of a camera built on a pinhole, which begins with them, or such a block in T.
  template <typename Block>
  void write_pinhole_members(Block& block) const {
    using Vec4 = decltype(block.eye_near);  // float for the kernels, T for a math class
    const auto& cam = math_.cam;
    block.eye_near = Vec4(cam.eye_near);
    block.right_far = Vec4(cam.right_far);
    block.down = Vec4(cam.down);
    block.forward = Vec4(cam.forward);
    block.intrinsics = Vec4(cam.intrinsics);
    block.image = Vec4(cam.image);
  }

 private:
  using TextCamera<T, device_math::PinholeCameraMath>::math_;
  using FrameCamera<T>::frame_;
  using FrameCamera<T>::width_;
  using FrameCamera<T>::height_;
  using FrameCamera<T>::near_;
  using FrameCamera<T>::far_;

  T fx_, fy_, cx_, cy_;
};

extern template class PinholeCamera<float>;
extern template class PinholeCamera<double>;

}  // namespace occam
