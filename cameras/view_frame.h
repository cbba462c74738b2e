#pragma once
// An orthonormal camera frame: eye position plus right, down and forward axes. Image y grows
// downward, so (right, down, forward) is right-handed and matches Vulkan's framebuffer.
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "math/vector.h"
#include "params/param.h"

namespace occam {

template <typename T>
struct ViewFrame {
  Vec3<T> eye{0};
  Vec3<T> right{1, 0, 0};
  Vec3<T> down{0, -1, 0};
  Vec3<T> forward{0, 0, -1};

  Vec3<T> to_view(const Vec3<T>& world) const {
    const Vec3<T> d = world - eye;
    return {glm::dot(d, right), glm::dot(d, down), glm::dot(d, forward)};
  }
  Vec3<T> direction_to_view(const Vec3<T>& d) const {
    return {glm::dot(d, right), glm::dot(d, down), glm::dot(d, forward)};
  }
  Vec3<T> direction_to_world(const Vec3<T>& v) const {
    return v.x * right + v.y * down + v.z * forward;
  }

  // Frame from the "position", "look_at" and "up" parameters, built in double then rounded, so
  // float and double cameras describe the same frame. Degenerate choices are located errors.
  static ViewFrame from_params(const ResolvedParams& p) {
    const glm::dvec3 eye = p.get_vec3("position");
    const glm::dvec3 view = p.get_vec3("look_at") - eye;
    if (glm::length(view) <= 1e-12 * std::max(1.0, glm::length(eye)))
      p.fail("look_at", "must differ from position");
    const glm::dvec3 f = glm::normalize(view);
    const glm::dvec3 up = p.get_vec3("up");
    const glm::dvec3 r = glm::cross(f, up);
    if (glm::length(up) == 0.0 || glm::length(r) <= 1e-9 * glm::length(up))
      p.fail("up", "must not be zero or parallel to the viewing direction (look_at - position)");
    const glm::dvec3 right = glm::normalize(r);
    ViewFrame frame;
    frame.eye = Vec3<T>(eye);
    frame.forward = Vec3<T>(f);
    frame.right = Vec3<T>(right);
    frame.down = Vec3<T>(glm::cross(f, right));
    return frame;
  }
};

// The parameter specs every frame-based camera shares.
inline std::vector<ParamSpec> view_frame_specs() {
  return {
      {"position", ParamType::kVec3, glm::dvec3(0, 0, 5), "centre of projection (world)"},
      {"look_at", ParamType::kVec3, glm::dvec3(0, 0, 0),
       "point the optical axis passes through (world)"},
      {"up", ParamType::kVec3, glm::dvec3(0, 1, 0), "world direction that appears up in the image"},
  };
}

// Resolution and depth range specs, shared likewise.
inline std::vector<ParamSpec> image_specs(double default_near, double near_min,
                                          bool near_min_open) {
  return {
      {"width", ParamType::kInt, int64_t(256), "image width in pixels", 1, 16384},
      {"height", ParamType::kInt, int64_t(256), "image height in pixels", 1, 16384},
      {"near", ParamType::kFloat, default_near, "nearest depth stored", near_min, 1e30,
       near_min_open, true},
      {"far", ParamType::kFloat, 1000.0, "farthest depth stored; must exceed near", 0.0, 1e30, true,
       true},
  };
}

}  // namespace occam
