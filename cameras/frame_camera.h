#pragma once
// Shared state of cameras built on one eye frame and a rectangular image (pinhole, orthographic,
// and the reference camera of non-pinhole models): the frame, the resolution and the depth range,
// read from the parameters that view_frame_specs() and image_specs() declare.
#include "cameras/camera.h"
#include "cameras/view_frame.h"

namespace occam {

template <typename T>
class FrameCamera : public Camera<T> {
 public:
  int width() const override { return width_; }
  int height() const override { return height_; }
  T near_depth() const override { return near_; }
  T far_depth() const override { return far_; }
  const ViewFrame<T>& frame() const { return frame_; }
  // The frame with y flipped to point up (Camera::world_to_camera).
  std::optional<glm::dmat4> world_to_camera() const override {
    return glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, -1, 0, 0), glm::dvec4(0, 0, 1, 0),
                      glm::dvec4(0, 0, 0, 1)) *
           world_to_view();  // diagonal: columns and rows alike
  }

 protected:
  explicit FrameCamera(const ResolvedParams& p)
      : frame_(ViewFrame<T>::from_params(p)),
        width_(int(p.get_int("width"))),
        height_(int(p.get_int("height"))),
        near_(T(p.get_float("near"))),
        far_(T(p.get_float("far"))) {
    if (!(p.get_float("far") > p.get_float("near"))) p.fail("far", "must be greater than near");
  }

  bool in_depth_range(T depth) const { return depth >= near_ && depth <= far_; }  // false for NaN

  // World to the frame's view space (right, down, forward), the one the cameras' math works in.
  glm::dmat4 world_to_view() const {
    const glm::dvec3 e(frame_.eye), r(frame_.right), d(frame_.down), f(frame_.forward);
    return from_rows(glm::dvec4(r, -glm::dot(r, e)), glm::dvec4(d, -glm::dot(d, e)),
                     glm::dvec4(f, -glm::dot(f, e)), glm::dvec4(0, 0, 0, 1));
  }
  // The matrix written as it reads: glm's constructor takes columns.
  static glm::dmat4 from_rows(const glm::dvec4& r0, const glm::dvec4& r1, const glm::dvec4& r2,
                              const glm::dvec4& r3) {
    return glm::transpose(glm::dmat4(r0, r1, r2, r3));
  }

  // The block members every frame camera's math reads (common/view_frame.glsl): eye and near,
  // right and far, down, forward, in the block's own precision.
  template <typename Block>
  void write_frame_members(Block& block) const {
    using V = decltype(block.eye_near);
    using S = typename V::value_type;
    block.eye_near = V(glm::vec<3, S>(frame_.eye), S(near_));
    block.right_far = V(glm::vec<3, S>(frame_.right), S(far_));
    block.down = V(glm::vec<3, S>(frame_.down), S(0));
    block.forward = V(glm::vec<3, S>(frame_.forward), S(0));
  }

  ViewFrame<T> frame_;
  int width_, height_;
  T near_, far_;
};

}  // namespace occam
