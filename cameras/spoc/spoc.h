#pragma once
// Single-pole occlusion camera (SPOC): a reference pinhole whose image is radially distorted
// around a pole, by an amount that depends on depth, so that samples just behind an occluder's
// silhouette move out into view.
//
// The form is a reconstruction, not the published formula, which could not be read. It preserves
// what the sources state: the distortion is radial in the image and centred on the occluder; it
// depends on depth, so rays are 3-D curves; forward projection is closed-form and fast; the
// ray-plane undistortion is closed-form (a quadratic).
//
//   (u, v, z) = PPC(P), r = |(u, v) - pole|, e = ((u, v) - pole) / r
//   g(z) = clamp((z - z_s) / (z_e - z_s), 0, 1)            the depth ramp
//   f(r) = max(0, 1 - r/R)  (linear)  or  4 (r/R)(1 - r/R) for r < R  (bump)
//   r' = r + D g(z) f(r),  image point = pole + r' e
//
// Stored depth: the reference pinhole's z, as for the pinhole; it is monotone along every ray.
// Rays are straight PPC rays where g is constant (in front of z_s and behind z_e) and bend
// within the ramp; ray() lists no straight pieces but says where the ray bends. With the PPC's
// image-to-direction map affine, a ray is X(z) = E + z a + z r(z) b for fixed a, b (b the world
// direction of a unit of r along e), and r is monotone in z between the ends of a stretch
// [z0, z1]: the stretch lies in the quadrilateral of points z in [z0, z1] on the reference rays
// of radii r(z0) to r(z1), and strays from its chord by at most z1 |r(z1) - r(z0)| |b|
// (curve_bound).
//
// Units carry across scenes: ramp depths are bounding radii from the pole's depth (negative: in
// front of the pole), displacement D and falloff R are in units of the bounding sphere's image
// radius r_b. Domain edges: the linear profile with outward D has a hole (no preimage for
// r' < D g) and the pole itself has no direction (empty); inward linear D sends the core
// r < |D g| / (1 + |D g| / R) through the pole, and those points have no projection. The bump has
// neither, and is fold-free while |D| < R/4; the linear profile while D < R. Folding combinations
// are rejected at construction.
#include <string_view>

#include "cameras/image_pole.h"
#include "cameras/pinhole/pinhole.h"
#include "cameras/text_camera.h"
#include "shaders/device_dialect.h"
#include "shaders/device_interface.h"

namespace occam {
namespace device_math {

// The math the camera's kernels run (shaders/cameras/spoc.glsl), over its block in T.
template <typename T>
struct SpocMath {
  OCCAM_DIALECT_TYPES(T)
  OCCAM_BLOCK(SpocBlock, OCCAM_SPOC_MEMBERS);
  SpocBlock cam{};
#undef OCCAM_CAMERA_GLSL  // the text's kernel guard: each camera's math includes its own text
#include "shaders/cameras/spoc.glsl"
};

}  // namespace device_math

template <typename T>
class SpocCamera final : public TextCamera<T, device_math::SpocMath>, public HasImagePole<T> {
 public:
  static constexpr std::string_view kName = "spoc";
  static constexpr std::string_view kSummary =
      "single-pole occlusion camera: depth-dependent radial distortion of a pinhole";
  static const ParamTable& parameters();
  // Placement: the reference pinhole's field of view, the pole at the object's centre and the
  // bounding radius as the unit of the ramp.
  static void fit_to_object(const ObjectView& view, ParamSet& params) {
    PinholeCamera<double>::fit_to_object(view, params);
    params.set("pole", view.sphere.center);
    params.set("bounding_radius", view.sphere.radius);
  }
  // The contract runs the bump profile too (the defaults are linear), and a linear profile whose
  // hole covers pixels at every depth.
  static std::vector<NamedParams> contract_parameter_sets();

  explicit SpocCamera(const ResolvedParams& params);

  std::string_view name() const override { return kName; }
  CameraCaps caps() const override {
    return {.linear_rays = false,
            .piecewise_linear_rays = false,
            .perspective_dda = false,
            .raster_capture = true,
            .lines_image_to_lines = false,
            .stretch_bound = true};
  }

  PixelRay<T> ray(const Vec2<T>& pixel) const override;
  std::optional<CurveBound<T>> curve_bound(const Vec2<T>& pixel, T d0, T d1) const override;

  const PinholeCamera<T>& reference() const override { return reference_; }
  Vec2<T> pole_pixel() const override { return pole_; }
  T displacement_px() const override { return displacement_; }
  // The linear resolution the field of view's widening costs (0 when widen_fov is off).
  T resolution_lost() const override { return T(1) - T(1) / fov_scale_; }
  T falloff_px() const { return falloff_; }
  T ramp(T z) const;  // g(z)
  // The radial map r -> r' at depth z, and its inverse (empty where r' has no preimage).
  T distort(T r, T z) const;
  std::optional<T> undistort(T r_prime, T z) const override;

 private:
  using FrameCamera<T>::in_depth_range;
  using TextCamera<T, device_math::SpocMath>::math_;

  PinholeCamera<T> reference_;
  T fov_scale_;
  Vec2<T> pole_;             // pole pixel in the reference image
  T pole_depth_;             // z0
  T ramp_start_, ramp_end_;  // z_s, z_e (absolute depths)
  T displacement_;           // D in pixels
  T falloff_;                // R in pixels
  bool bump_;
  // The reference ray through the pole advances by pole_per_depth_ per unit of depth, and by the
  // others more per pixel along x and y of its pixel (ppc_per_depth is affine): curve_bound's a, b.
  Vec3<T> pole_per_depth_, per_pixel_x_, per_pixel_y_;
};

extern template class SpocCamera<float>;
extern template class SpocCamera<double>;

}  // namespace occam
