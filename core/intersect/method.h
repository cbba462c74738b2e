#pragma once
// Intersection methods: how a world ray is answered by an impostor, and why each ray ended.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "cameras/camera.h"
#include "shaders/device_interface.h"
#include "util/error.h"

namespace occam {

// The numbers the kernels read (shaders/device_interface.h).
enum class Method : uint32_t {
  kBillboard = device::kBillboard,
  kEnvmap = device::kEnvmap,
  kLinearBinary = device::kLinearBinary,
  kDda = device::kDda,
  kCurve = device::kCurve,
  kHierarchical = device::kHierarchical,
  kParallaxCube = device::kParallaxCube,
  kDistanceImpostor = device::kDistanceImpostor,
  // Screen-space reflections: hierarchical's search of the eye's own depth buffer, never of the
  // point's impostor; no kernel reads the number (searched_as gives what the kernels run).
  kSsr = device::kDistanceImpostor + 1,
};
inline constexpr std::array kAllMethods = {
    Method::kBillboard, Method::kEnvmap,       Method::kLinearBinary, Method::kDda,
    Method::kCurve,     Method::kHierarchical, Method::kParallaxCube, Method::kDistanceImpostor,
    Method::kSsr};

// Whether `m` answers from a cube map around the reflector (EnvironmentMap, envmap.comp) rather
// than from the point's depth impostor.
constexpr bool answers_from_cube(Method m) {
  return m == Method::kEnvmap || m == Method::kParallaxCube || m == Method::kDistanceImpostor;
}
// The search the kernels run for `m`: ssr's is hierarchical's, on the eye's buffer.
constexpr Method searched_as(Method m) {
  return m == Method::kSsr ? Method::kHierarchical : m;
}
// Whether `m` answers from the point's impostor (the cube-map methods read their cube map, ssr
// the eye's buffer).
constexpr bool answers_from_impostor(Method m) {
  return !answers_from_cube(m) && m != Method::kSsr;
}

std::string_view method_name(Method m);
// What the method does, and on which cameras it takes which path (`occam methods describe`).
std::string_view method_description(Method m);
// Parses a method name; an unknown one is an error at `where` listing the known names.
Method parse_method(std::string_view name, const SourceLocation& where);
// Whether `m` can run on a camera with `caps` (dda needs perspective_dda), and why not.
bool method_supports(Method m, const CameraCaps& caps, std::string* why = nullptr);

// How hierarchical walks a camera's rays (run_search's walk): kWalkLines on perspective_dda
// cameras, kWalkStretches on cameras with stretch_bound, else the fallback kWalkGrouped.
uint32_t hierarchical_walk(const CameraCaps& caps);
// The walk in words, for `occam methods describe`.
std::string_view hierarchical_walk_name(uint32_t walk);

// Why a ray's search stopped; the kernels write the same numbers (shaders/device_interface.h).
enum class EndReason : uint32_t {
  kHit = device::kHit,
  kLeftImage = device::kLeftImage,    // the ray left the image or the impostor's bounds, no hit
  kOutOfSteps = device::kOutOfSteps,  // max_steps reached
  // Never inside the camera's domain (behind the eye, outside [near, far]).
  kOutsideDomain = device::kOutsideDomain,
  // Its only crossings sat on depth discontinuities (false hits rejected).
  kRejected = device::kRejected,
  kMissedBounds = device::kMissedBounds,  // the ray does not meet the impostor's bounding sphere
};
inline constexpr int kEndReasonCount = 6;
std::string_view end_reason_name(EndReason r);

// What a search answers for one ray, in the precision it ran in (the float32 reference and the
// GPU are float; the double twin measures their rounding, docs/precision.md).
template <typename T>
struct BasicRayOutcome {
  T t = 0;  // hit distance along the unit ray direction
  // The answer's world point (on the ray, except for envmap and parallax_cube).
  Vec3<T> position{0};
  uint32_t texel = 0;  // impostor texel of the hit (the cube maps': face * size^2 + texel)
  EndReason reason = EndReason::kLeftImage;
  uint32_t steps = 0;
  // Texels and pyramid cells read: one per step, plus the cells hierarchical's walk tested.
  uint32_t cells = 0;

  bool hit() const { return reason == EndReason::kHit; }
  // Every field alike (t and position exactly): how twins and reruns are held to each other.
  bool operator==(const BasicRayOutcome&) const = default;
};
using RayOutcome = BasicRayOutcome<float>;

}  // namespace occam
