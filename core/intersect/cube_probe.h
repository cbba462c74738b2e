#pragma once
// What the cube-map methods besides envmap read: parallax_cube's probe and proxy, and
// distance_impostor's secant iterations. The [intersect] keys probe_offset, proxy, proxy_scale
// and iterations hold them (core/experiment/spec/point_settings.cpp).
#include <cstdint>
#include <string_view>

#include <glm/glm.hpp>

#include "intersect/method.h"
#include "math/bounds.h"
#include "shaders/device_interface.h"

namespace occam {

enum class ProbeProxy : uint32_t { kSphere = device::kProxySphere, kBox = device::kProxyBox };
std::string_view probe_proxy_name(ProbeProxy proxy);

struct CubeProbeSettings {
  // The cube map's centre, from the reflector's centre: the rays start on the reflector, so a
  // probe there sees what they see (at the object's centre it would sit inside the object).
  glm::dvec3 probe_offset{0.0};
  // parallax_cube's proxy: the object's bounding sphere or axis-aligned box, scaled about its
  // centre by proxy_scale.
  ProbeProxy proxy = ProbeProxy::kSphere;
  double proxy_scale = 1.0;
  int iterations = 8;  // distance_impostor's secant steps (as Szirmay-Kalos et al. 2005)
};

// One lookup of a cube map: the method and, for parallax_cube, its proxy in world space.
struct CubeQuery {
  Method method = Method::kEnvmap;
  ProbeProxy proxy = ProbeProxy::kSphere;
  glm::dvec3 proxy_centre{0.0};
  double proxy_radius = 0.0;          // kSphere
  glm::dvec3 proxy_half_extent{0.0};  // kBox
  int iterations = 8;
};

// The query of cube method `m` (answers_from_cube) with `settings`, its proxy made from the
// object's bounds.
CubeQuery cube_query(Method m, const CubeProbeSettings& settings, const BoundingSphere& sphere,
                     const Bounds3& box);

// The query in the kernel's block (its lookup and proxy members).
void fill_cube_query(const CubeQuery& query, device::CubeBlock& block);

}  // namespace occam
