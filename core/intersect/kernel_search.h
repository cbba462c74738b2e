#pragma once
// The CPU search compiled for one camera class, as its kernel is (intersect.comp.<camera>): the
// search text calls the camera's own text (its math class, shaders/cameras/<name>.glsl) directly,
// so each probe is inlined arithmetic rather than a virtual call through the contract. Where the
// text declares no piece map, piece list or stretch bound, the kernels' defaults hold
// (common/single_piece.glsl, common/unbounded_stretch.glsl), as Camera's defaults do.
//
// A camera class gets it by exposing its text: `const Math& math() const` (camera_entry,
// cameras/registry.h, looks for it); without it the search calls the camera through the
// contract (ContractCameraText, intersect/search.h). Both run the same text and give the same
// answers.
#include <span>

#include "intersect/search.h"

namespace occam {
namespace device_math {

template <typename Math>
class KernelCameraText {
 public:
  using T = typename Math::real;
  OCCAM_DIALECT_TYPES(T)
  static constexpr int kMaxSpans = [] {
    if constexpr (requires { Math::CAM_MAX_SPANS; })
      return int(Math::CAM_MAX_SPANS);
    else
      return 1;
  }();

  KernelCameraText(const Math& math, bool depth_is_w) : math_(math), depth_is_w_(depth_is_w) {}

  bool cam_project(vec3 x, vec2& pixel, real& depth) const {
    return math_.cam_project(x, pixel, depth);
  }
  bool cam_ray_speed(vec3 x, vec3 dir, real& speed) const {
    return math_.cam_ray_speed(x, dir, speed);
  }
  bool cam_project_in_piece(vec3 x, int piece, vec2& pixel, real& w, real& depth) const {
    if constexpr (requires { math_.cam_project_in_piece(x, piece, pixel, w, depth); }) {
      return math_.cam_project_in_piece(x, piece, pixel, w, depth);
    } else {
      const bool ok = math_.cam_project(x, pixel, depth);
      w = depth;
      return ok;
    }
  }
  int cam_projective_spans(vec3 origin, vec3 dir, real t0, real t1, vec3* spans) const {
    if constexpr (requires { math_.cam_projective_spans(origin, dir, t0, t1, spans); }) {
      return math_.cam_projective_spans(origin, dir, t0, t1, spans);
    } else {
      spans[0] = vec3(t0, t1, real(0));
      return 1;
    }
  }
  bool cam_depth_affine_in_w(int piece) const {
    if constexpr (requires { math_.cam_depth_affine_in_w(piece); })
      return math_.cam_depth_affine_in_w(piece);
    else
      return depth_is_w_;
  }
  bool cam_stretch_bound(vec3 origin, vec3 dir, real t0, real t1, vec4& box, vec2& depth) const {
    if constexpr (requires { math_.cam_stretch_bound(origin, dir, t0, t1, box, depth); }) {
      return math_.cam_stretch_bound(origin, dir, t0, t1, box, depth);
    } else {
      box = vec4(real(-3.0e38), real(-3.0e38), real(3.0e38), real(3.0e38));
      depth = vec2(real(-3.0e38), real(3.0e38));
      return true;
    }
  }

 private:
  // A copy: the text's functions, written in GLSL, cannot be const-qualified.
  mutable Math math_;
  bool depth_is_w_;
};

}  // namespace device_math

// Where GCC targets x86-64, the search is compiled twice, for the generic x86-64 and for AVX2
// (with SSE4.1's one-instruction floor, which the walk's cell lookup and every probe take), and
// the loader picks the copy the machine runs. The answers are the same: AVX2 without FMA leaves
// the compiler no multiply-add to contract, and the rest is IEEE either way. Clang multiversions
// no templates.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define OCCAM_SEARCH_CLONES gnu::target_clones("avx2", "default"),
#else
#define OCCAM_SEARCH_CLONES
#endif

// Answers rays[i] into out[i] with the search compiled for the camera class `Model`; false, and
// nothing answered, when the target's camera is not a Model<float>.
// Flattened: every function of the search text and the camera's text is inlined into the loop,
// so a probe's projection is not a call.
template <typename Model>
[[OCCAM_SEARCH_CLONES gnu::flatten]] bool search_with_kernel_text(Method method,
                                                                  const ImpostorTarget& target,
                                                                  const IntersectParams& params,
                                                                  std::span<const Ray> rays,
                                                                  std::span<RayOutcome> out) {
  const auto* camera = dynamic_cast<const Model*>(&target.camera);
  if (!camera) return false;
  using Math = std::remove_cvref_t<decltype(camera->math())>;
  using Text = device_math::KernelCameraText<Math>;
  device_math::ImpostorSearch<float, Text> search(
      target, Text(camera->math(), camera->caps().depth_is_w), params);
  for (size_t i = 0; i < rays.size(); ++i) out[i] = search.run(method, rays[i]);
  return true;
}

}  // namespace occam
