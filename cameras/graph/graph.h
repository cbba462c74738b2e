#pragma once
// Graph camera (after Popescu, Rosen and Adamo-Villani 2009): a root pinhole whose frustum is
// bent, split and merged by planes into a graph of pinhole frusta, so that one image shows
// regions no single pinhole sees at once, around an occluder or a corner.
//
// The construction is a reconstruction, with these choices:
// - bend: beyond a plane, rays continue from where they cross it, away from a new eye. A split
//   divides a frustum by a plane through its eye into two children that keep the eye (bend them
//   to give them their own). A merge ends the two branches of one split at a common plane and
//   continues them from one new eye.
// - Every frustum is the root image's rectangle (plus a guard band of one pixel) pulled back
//   through its chain of plane-to-plane central projections, so one projective 3x4 matrix maps
//   it to the image, and planes bound it. The domain is their union: unlike a pinhole, points
//   that would image outside the rectangle have no projection.
// - Stored depth: the length of the pixel's polyline, with the root leg counted in z as the
//   pinhole counts it (so a graph without operations is the pinhole), and each later leg in
//   world length. It is continuous across planes and strictly increasing along every ray, and
//   it keeps world units, so the thickness test means the same in every frustum. A frustum
//   index plus leaf depth would order samples too, but jumps at every plane and loses units.
// - Rays are polylines: ray() lists the straight pieces, one per frustum crossed.
//
// Operations (graph_ops.h) place points in the anchor frame: origin `anchor`, axes right, up and
// forward of the root camera, unit `bounding_radius`.
#include <string_view>
#include <utility>

#include "cameras/graph/graph_frusta.h"
#include "cameras/graph/graph_math.h"
#include "cameras/pinhole/pinhole.h"
#include "cameras/reference_pinhole.h"
#include "cameras/text_camera.h"

namespace occam {

template <typename T>
class GraphCamera final : public TextCamera<T, device_math::GraphMath>,
                          public HasReferencePinhole<T> {
 public:
  static constexpr std::string_view kName = "graph";
  static constexpr std::string_view kSummary =
      "graph camera: pinhole frusta joined by bend, split and merge planes; polyline rays";
  static const ParamTable& parameters();
  // Placement: the root pinhole's field of view, and the anchor frame on the object.
  static void fit_to_object(const ObjectView& view, ParamSet& params) {
    PinholeCamera<double>::fit_to_object(view, params);
    params.set("anchor", view.sphere.center);
    params.set("bounding_radius", view.sphere.radius);
  }
  // The contract runs a second graph: a split whose halves bend toward eyes of their own.
  static std::vector<NamedParams> contract_parameter_sets();

  explicit GraphCamera(const ResolvedParams& params);

  std::string_view name() const override { return kName; }
  CameraCaps caps() const override {
    return {.linear_rays = false,
            .piecewise_linear_rays = true,
            .perspective_dda = true,
            .depth_is_w = false,
            .raster_capture = true,
            .lines_image_to_lines = true};
  }
  int capture_passes() const override { return int(frusta_.pieces.size()); }
  std::vector<Vec4<T>> capture_piece_bounds(int piece) const override;

  PixelRay<T> ray(const Vec2<T>& pixel) const override;
  std::vector<uint32_t> shader_constants() const override;

  const PinholeCamera<T>& reference() const override { return root_; }
  const GraphFrusta<T>& frusta() const { return frusta_; }
  // The frustum holding a point (-1: none), for tests and reports.
  int frustum_of(const Vec3<T>& world) const { return math_.graph_locate(world); }

 private:
  using TextCamera<T, device_math::GraphMath>::math_;

  PinholeCamera<T> root_;
  GraphFrusta<T> frusta_;
};

extern template class GraphCamera<float>;
extern template class GraphCamera<double>;

}  // namespace occam
