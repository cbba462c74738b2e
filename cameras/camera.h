#pragma once
// The camera-model contract. Every impostor, intersection method and experiment reaches a camera
// through this interface, so it is written for lines (pinhole), curves (SPOC) and polylines
// (graph camera) alike.
//
// Conventions, shared with the GLSL side (shaders/cameras/<name>.glsl):
// - Image points are continuous pixel coordinates: x right, y down, (0, 0) at the top-left corner
//   of the image and pixel (i, j) centred at (i + 0.5, j + 0.5).
// - Depth is the camera's own monotone parameter along each pixel's ray; each model's doc block
//   says what it is. A pixel's ray is the curve X(depth) = unproject(pixel, depth).
// - Nothing here returns NaN or Inf: points outside a camera's domain (behind the eye, outside
//   [near, far], in a hole) give an empty optional.
#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "math/vector.h"

namespace occam {

// What a model can promise, so algorithms choose a path instead of hitting "not implemented".
struct CameraCaps {
  bool linear_rays = false;            // every pixel ray is one straight segment (pinhole, ortho)
  bool piecewise_linear_rays = false;  // rays are polylines whose pieces ray() lists (graph)
  bool perspective_dda = false;  // world lines image to lines, piece by piece, along which 1/w is
                                 // affine (see projective_spans): DDA works
  bool depth_is_w = false;       // the stored depth is that w (pinhole), so DDA needs no projection
  bool raster_capture = false;   // capture.vert.<name> rasterizes its impostor
  // World segments image to straight segments (within each capture piece), so raster capture
  // draws triangles as they are; without it capture subdivides them first. A ray-shape flag does
  // not say this: a fisheye has straight rays, yet curved images of straight edges.
  bool lines_image_to_lines = false;
  // stretch_bound bounds every stretch of a world ray conservatively (the SPOC), so hierarchical
  // walks curved rays stretch by stretch; without it they get the grouped march.
  bool stretch_bound = false;
  // An image axis is orthographic: along it a pixel moves with the world point's position, not
  // with its angle from an eye (the orthographic camera's both axes, a push-broom's one), so a
  // far plane far out costs float pixel resolution everywhere.
  bool orthographic_axis = false;
};

template <typename T>
struct ImagePoint {
  Vec2<T> pixel;
  T depth;
};

// One straight piece of a pixel's ray: X(depth) = origin + depth * per_depth for depth in
// [depth_begin, depth_end]. A line in depth, not in unit length, so pieces chain by depth.
template <typename T>
struct RaySegment {
  Vec3<T> origin;
  Vec3<T> per_depth;
  T depth_begin;
  T depth_end;

  Vec3<T> at(T depth) const { return origin + depth * per_depth; }
};

template <typename T>
struct PixelRay {
  static constexpr int kMaxSegments = 8;
  std::array<RaySegment<T>, kMaxSegments> segments{};
  int segment_count = 0;  // 0 for curved rays (evaluate unproject(pixel, depth)) and holes
  // No depth of the pixel has a preimage (outside a fisheye's image circle, a linear SPOC's hole
  // at the pole, a non-finite pixel): callers skip it instead of sampling a curve that is not
  // there. Never set together with pieces.
  bool hole = false;
  T depth_begin = 0;  // the ray's whole depth interval
  T depth_end = 0;
  // Curved rays run straight at depths outside [bend_begin, bend_end] (a SPOC's in front of its
  // depth ramp and behind it): on either side, between two depths where it is defined, it is
  // defined throughout and follows the segment joining its points there. A trace takes each side
  // as one chord (capture/ray_chords.h). The whole ray unless the camera narrows it.
  T bend_begin = std::numeric_limits<T>::lowest();
  T bend_end = std::numeric_limits<T>::max();

  static PixelRay none(T begin, T end) {
    PixelRay r;
    r.hole = true;
    r.depth_begin = begin;
    r.depth_end = end;
    return r;
  }
};

// A stretch t in [t_begin, t_end] of a world ray inside one projective piece of a camera.
template <typename T>
struct ProjectiveSpan {
  T t_begin = 0, t_end = 0;
  int piece = 0;
};

// A point under one piece's projective map: its pixel, the divisor w (1/w and t/w are affine in
// the image along a world line) and the camera's depth there.
template <typename T>
struct ProjectivePoint {
  Vec2<T> pixel;
  T w;
  T depth;
};

// A conservative bound over a stretch of a world ray (Camera::stretch_bound): every point of the
// stretch that projects has its pixel in [pixel_lo, pixel_hi] and its depth in
// [depth_lo, depth_hi].
template <typename T>
struct StretchBound {
  Vec2<T> pixel_lo, pixel_hi;
  T depth_lo, depth_hi;
};

// A stretch of a pixel's ray, depths d0 to d1 (Camera::curve_bound): a box holding
// unproject(pixel, d) for every d between, and a bound on its distance from the point at depth d
// of its chord (the segment from unproject(pixel, d0) to unproject(pixel, d1), linear in depth),
// 0 where the ray runs straight.
template <typename T>
struct CurveBound {
  Vec3<T> lo, hi;
  T deviation;
};

template <typename T>
class Camera {
 public:
  virtual ~Camera() = default;

  virtual std::string_view name() const = 0;
  virtual CameraCaps caps() const = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual T near_depth() const = 0;
  virtual T far_depth() const = 0;

  // World point -> image point and depth; empty outside the camera's domain. Points that project
  // outside the image rectangle are still returned: intersection clips, not projection.
  virtual std::optional<ImagePoint<T>> project(const Vec3<T>& world) const = 0;
  // Image point and depth -> world point; empty where the pair has no preimage.
  virtual std::optional<Vec3<T>> unproject(const Vec2<T>& pixel, T depth) const = 0;
  // The pixel's ray with its straight pieces (none for curved rays), or a hole (PixelRay::none);
  // segment_count < 0 never.
  virtual PixelRay<T> ray(const Vec2<T>& pixel) const = 0;
  // How fast a world ray through `world` with direction `direction` moves in the image, in pixels
  // per unit of world length (|J d| / |d|). Empty outside the domain. Drives step control.
  virtual std::optional<T> ray_speed(const Vec3<T>& world, const Vec3<T>& direction) const = 0;

  // Draws a raster capture takes: one per frustum for cameras built of several projective
  // pieces (capture.vert.<name> reads gl_InstanceIndex as the piece), else one.
  virtual int capture_passes() const { return 1; }
  // Half-spaces dot(n, x) + w >= 0 that bound capture piece `piece`, so a capture may skip the
  // triangles wholly outside it; empty when there is nothing to cull by.
  virtual std::vector<Vec4<T>> capture_piece_bounds(int /*piece*/) const { return {}; }

  // For perspective_dda cameras: the stretches of origin + t dir, t in [t0, t1], in order, each
  // inside one projective piece (at most out.size()); returns how many. One piece by default.
  static constexpr int kMaxProjectiveSpans = 16;
  virtual int projective_spans(const Vec3<T>& /*origin*/, const Vec3<T>& /*dir*/, T t0, T t1,
                               std::array<ProjectiveSpan<T>, kMaxProjectiveSpans>& out) const {
    out[0] = {t0, t1, 0};
    return 1;
  }
  // The point under piece `piece`'s map; by default the projection, with w = depth.
  virtual std::optional<ProjectivePoint<T>> project_in_piece(const Vec3<T>& world,
                                                             int /*piece*/) const {
    const auto p = project(world);
    if (!p) return std::nullopt;
    return ProjectivePoint<T>{p->pixel, p->depth, p->depth};
  }

  // Whether the camera's depth is an affine function of w on piece `piece`, so that along a world
  // line's stretch in the piece it is monotone and follows from the stretch's ends (hierarchical
  // bounds it so, shaders/common/line_walk.glsl). True where the depth is w.
  virtual bool depth_affine_in_w(int /*piece*/) const { return caps().depth_is_w; }

  // For cameras with caps().stretch_bound: a conservative bound over origin + t dir, t in
  // [t0, t1] (hierarchical skips a stretch whose bound shows it cannot meet the surface,
  // shaders/common/stretch_walk.glsl); empty when no point of it projects. The default bounds
  // nothing: the whole plane and every depth.
  virtual std::optional<StretchBound<T>> stretch_bound(const Vec3<T>& /*origin*/,
                                                       const Vec3<T>& /*dir*/, T /*t0*/,
                                                       T /*t1*/) const {
    const T big = T(3.0e38);  // finite in float too
    return StretchBound<T>{Vec2<T>(-big), Vec2<T>(big), -big, big};
  }

  // Where the pixel's ray lies between depths d0 <= d1 (CurveBound); empty where the ray is not
  // defined at every depth between, or the camera knows no bound. The exact capture trusts it to
  // take one chord where the ray stays within its tolerance and to skip stretches whose box meets
  // no geometry (capture/ray_chords.h).
  virtual std::optional<CurveBound<T>> curve_bound(const Vec2<T>& /*pixel*/, T /*d0*/,
                                                   T /*d1*/) const {
    return std::nullopt;
  }

  // The camera as OpenEXR's standard attributes worldToCamera and worldToNDC describe an image's
  // camera (RenderMan's conventions), for column vectors, so a file says how it was made without
  // occam. Camera space: the eye at the origin, x right, y up, z forward (left-handed). NDC,
  // after the divide by w: (0, 0) the image's top-left corner and (1, 1) its bottom-right (pixel
  // coordinates over width and height), z 0 at near and 1 at far. Empty where the camera has no
  // such frame, or no projection one matrix can hold (a curved or piecewise one).
  virtual std::optional<glm::dmat4> world_to_camera() const { return std::nullopt; }
  virtual std::optional<glm::dmat4> world_to_ndc() const { return std::nullopt; }

  // Specialization constants 0, 1, ... for this camera's kernels, such as the sizes of its tables
  // so loops run to known bounds; without them the GLSL defaults (its largest sizes) hold.
  virtual std::vector<uint32_t> shader_constants() const { return {}; }

  // The camera's block (shaders/device_interface.h) as its kernels read it: always float.
  virtual std::vector<std::byte> pack_std140() const = 0;
};

}  // namespace occam
