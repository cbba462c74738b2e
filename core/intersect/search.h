#pragma once
// The CPU reference's search: the text the kernels run (shaders/common/impostor_search.glsl and
// pyramid_walk.glsl), included here in a class template whose `real` is the precision T of its
// camera, over the same knobs, the same stored depths and the same pyramid cells. What that text
// calls, this class provides from the C++ camera and impostor.
#include <array>
#include <cstdint>
#include <utility>

#include "intersect/impostor_target.h"
#include "intersect/intersect_params.h"
#include "intersect/method.h"
#include "intersect/search_block.h"
#include "math/ray.h"
#include "shaders/device_dialect.h"
#include "shaders/device_interface.h"

namespace occam::device_math {

// A camera as the search text calls it (the cam_* functions of shaders/cameras/*.glsl), through
// the C++ contract: any Camera<T>, a virtual call per probe. Cameras whose class exposes its
// text's math get KernelCameraText instead (intersect/kernel_search.h).
template <typename T>
class ContractCameraText {
 public:
  OCCAM_DIALECT_TYPES(T)
  static constexpr int kMaxSpans = Camera<T>::kMaxProjectiveSpans;

  explicit ContractCameraText(const Camera<T>& camera) : camera_(camera) {}

  bool cam_project(vec3 x, vec2& pixel, real& depth) const {
    const auto p = camera_.project(x);
    pixel = p ? p->pixel : vec2(0);
    depth = p ? p->depth : real(0);
    return p.has_value();
  }
  bool cam_ray_speed(vec3 x, vec3 dir, real& speed) const {
    const auto s = camera_.ray_speed(x, dir);
    speed = s ? *s : real(0);
    return s.has_value();
  }
  bool cam_project_in_piece(vec3 x, int piece, vec2& pixel, real& w, real& depth) const {
    const auto p = camera_.project_in_piece(x, piece);
    pixel = p ? p->pixel : vec2(0);
    w = p ? p->w : real(0);
    depth = p ? p->depth : real(0);
    return p.has_value();
  }
  int cam_projective_spans(vec3 origin, vec3 dir, real t0, real t1, vec3* spans) const {
    std::array<ProjectiveSpan<T>, kMaxSpans> pieces;
    const int count = camera_.projective_spans(origin, dir, t0, t1, pieces);
    for (int i = 0; i < count; ++i) {
      const ProjectiveSpan<T>& s = pieces[size_t(i)];
      spans[i] = vec3(s.t_begin, s.t_end, real(s.piece));
    }
    return count;
  }
  bool cam_depth_affine_in_w(int piece) const { return camera_.depth_affine_in_w(piece); }
  bool cam_stretch_bound(vec3 origin, vec3 dir, real t0, real t1, vec4& box, vec2& depth) const {
    const auto b = camera_.stretch_bound(origin, dir, t0, t1);
    box = b ? vec4(b->pixel_lo, b->pixel_hi) : vec4(0);
    depth = b ? vec2(b->depth_lo, b->depth_hi) : vec2(0);
    return b.has_value();
  }

 private:
  const Camera<T>& camera_;
};

// The search over one impostor, in the precision T of its camera text `Text` (ContractCameraText
// or KernelCameraText): the same knobs, stored depths and pyramid cells as the kernels read.
template <typename T, typename Text = ContractCameraText<T>>
class ImpostorSearch {
 public:
  ImpostorSearch(const ImpostorTarget& target, Text camera, const IntersectParams& params)
      : target_(target),
        camera_(std::move(camera)),
        walk_(hierarchical_walk(target.camera.caps())),
        depth_is_w_(target.camera.caps().depth_is_w) {
    fill_search_block(target, params, search);
  }

  // The answer for one ray (its direction unit), with `cells` counting every texel and pyramid
  // cell the search read.
  BasicRayOutcome<T> run(Method method, const Ray& ray) {
    const Outcome o =
        run_search(uint(method), walk_, depth_is_w_, vec3(ray.origin), vec3(ray.direction));
    return {o.t, o.position, o.texel, EndReason(o.reason), o.steps, o.cells + o.steps};
  }

 private:
  OCCAM_DIALECT_TYPES(T)

  // SearchBlock (device_interface.h), in T.
  struct Knobs {
    OCCAM_DECLARE_MEMBERS(OCCAM_SEARCH_MEMBERS)
  };

  // The camera, as the kernels' cam_* functions.
  static constexpr int CAM_MAX_SPANS = Text::kMaxSpans;
  bool cam_project(vec3 x, vec2& pixel, real& depth) const {
    return camera_.cam_project(x, pixel, depth);
  }
  bool cam_ray_speed(vec3 x, vec3 dir, real& speed) const {
    return camera_.cam_ray_speed(x, dir, speed);
  }
  bool cam_project_in_piece(vec3 x, int piece, vec2& pixel, real& w, real& depth) const {
    return camera_.cam_project_in_piece(x, piece, pixel, w, depth);
  }
  int cam_projective_spans(vec3 origin, vec3 dir, real t0, real t1, vec3* spans) const {
    return camera_.cam_projective_spans(origin, dir, t0, t1, spans);
  }
  bool cam_depth_affine_in_w(int piece) const { return camera_.cam_depth_affine_in_w(piece); }
  bool cam_stretch_bound(vec3 origin, vec3 dir, real t0, real t1, vec4& box, vec2& depth) const {
    return camera_.cam_stretch_bound(origin, dir, t0, t1, box, depth);
  }

  // The impostor, as intersect.comp's buffers: an empty texel reads kEmptyDepth.
  real stored_depth(uint texel) const {
    return target_.image.covered(texel) ? real(target_.image.depth[texel]) : real(kEmptyDepth);
  }
  int pyramid_width(int level) const { return target_.pyramid.levels[size_t(level)].width; }
  int pyramid_height(int level) const { return target_.pyramid.levels[size_t(level)].height; }
  vec2 pyramid_cell(int level, int x, int y) const {
    return vec2(target_.pyramid.cell(level, x, y));
  }

  const ImpostorTarget& target_;
  Text camera_;  // target_'s camera, or its double twin
  // How it is searched (run_search; the kernels' kSearchWalkConstant, kSearchDepthIsWConstant).
  uint walk_;
  bool depth_is_w_;
  Knobs search;
  vec3 g_origin, g_dir;

#include "shaders/common/impostor_search.glsl"
};

}  // namespace occam::device_math
