#pragma once
// The C++ contract over a camera's shader text (shaders/cameras/<name>.glsl, included in the math
// class Math<T>): the text answers in bools and out parameters, as GLSL must; this base turns
// them into the contract's optionals, so a camera class holds only what is its own (parameters,
// placement, capabilities, the pixel ray). What it converts, each where the text defines it:
//   cam_project, cam_unproject, cam_ray_speed        project, unproject, ray_speed
//   cam_project_in_piece, cam_depth_affine_in_w      project_in_piece, depth_affine_in_w
//   cam_projective_spans (CAM_MAX_SPANS)             projective_spans
//   cam_stretch_bound                                stretch_bound
//   the block `cam` (OCCAM_BLOCK)                    pack_std140, block_layouts
// Where the text defines none, Camera's defaults hold, as the kernels' do
// (common/single_piece.glsl, common/unbounded_stretch.glsl).
#include <vector>

#include "cameras/frame_camera.h"
#include "cameras/std140.h"
#include "shaders/block_layout.h"

namespace occam {

template <typename T, template <typename> class Math>
class TextCamera : public FrameCamera<T> {
 public:
  using Text = Math<T>;
  // The block as the kernels read it: the text's, in float.
  using FloatBlock = decltype(Math<float>::cam);

  std::optional<ImagePoint<T>> project(const Vec3<T>& world) const override {
    ImagePoint<T> ip;
    if (!math_.cam_project(world, ip.pixel, ip.depth)) return std::nullopt;
    return ip;
  }
  std::optional<Vec3<T>> unproject(const Vec2<T>& pixel, T depth) const override {
    Vec3<T> p;
    if (!is_finite(pixel) || !math_.cam_unproject(pixel, depth, p) || !is_finite(p))
      return std::nullopt;
    return p;
  }
  std::optional<T> ray_speed(const Vec3<T>& world, const Vec3<T>& direction) const override {
    T speed = 0;
    if (!math_.cam_ray_speed(world, direction, speed)) return std::nullopt;
    return speed;
  }

  std::optional<ProjectivePoint<T>> project_in_piece(const Vec3<T>& world,
                                                     int piece) const override {
    if constexpr (requires(ProjectivePoint<T> & q) {
                    math_.cam_project_in_piece(world, piece, q.pixel, q.w, q.depth);
                  }) {
      ProjectivePoint<T> q;
      if (!math_.cam_project_in_piece(world, piece, q.pixel, q.w, q.depth)) return std::nullopt;
      return q;
    } else {
      return Camera<T>::project_in_piece(world, piece);
    }
  }
  bool depth_affine_in_w(int piece) const override {
    if constexpr (requires { math_.cam_depth_affine_in_w(piece); })
      return math_.cam_depth_affine_in_w(piece);
    else
      return Camera<T>::depth_affine_in_w(piece);
  }
  int projective_spans(
      const Vec3<T>& origin, const Vec3<T>& dir, T t0, T t1,
      std::array<ProjectiveSpan<T>, Camera<T>::kMaxProjectiveSpans>& out) const override {
    if constexpr (requires { Text::CAM_MAX_SPANS; }) {
      static_assert(Camera<T>::kMaxProjectiveSpans >= Text::CAM_MAX_SPANS);
      Vec3<T> spans[Text::CAM_MAX_SPANS];
      const int n = math_.cam_projective_spans(origin, dir, t0, t1, spans);
      for (int i = 0; i < n; ++i) out[size_t(i)] = {spans[i].x, spans[i].y, int(spans[i].z)};
      return n;
    } else {
      return Camera<T>::projective_spans(origin, dir, t0, t1, out);
    }
  }
  std::optional<StretchBound<T>> stretch_bound(const Vec3<T>& origin, const Vec3<T>& dir, T t0,
                                               T t1) const override {
    if constexpr (requires(glm::vec<4, T> & box, Vec2<T> & depth) {
                    math_.cam_stretch_bound(origin, dir, t0, t1, box, depth);
                  }) {
      glm::vec<4, T> box;
      Vec2<T> depth;
      if (!math_.cam_stretch_bound(origin, dir, t0, t1, box, depth)) return std::nullopt;
      return StretchBound<T>{{box.x, box.y}, {box.z, box.w}, depth.x, depth.y};
    } else {
      return Camera<T>::stretch_bound(origin, dir, t0, t1);
    }
  }

  std::vector<std::byte> pack_std140() const override {
    return block_bytes(cast_block<FloatBlock>(math_.cam));
  }
  // The block's layout and its member blocks', for the layout test (CameraEntry::block_layouts).
  static std::vector<device::BlockLayout> block_layouts() {
    return device::with_nested(FloatBlock::block_layout());
  }

  // The text its kernels run, over this camera's block in T (the CPU search calls it as they
  // do: intersect/kernel_search.h).
  const Text& math() const { return math_; }

 protected:
  explicit TextCamera(const ResolvedParams& params) : FrameCamera<T>(params) {}

  // Mutable since the included text's functions, written in GLSL, cannot be const-qualified;
  // they only read the block.
  mutable Text math_;
};

}  // namespace occam
