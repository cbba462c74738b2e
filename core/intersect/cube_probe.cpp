#include "intersect/cube_probe.h"

#include "util/error.h"

namespace occam {

std::string_view probe_proxy_name(ProbeProxy proxy) {
  return proxy == ProbeProxy::kBox ? "box" : "sphere";
}

CubeQuery cube_query(Method m, const CubeProbeSettings& settings, const BoundingSphere& sphere,
                     const Bounds3& box) {
  if (!answers_from_cube(m))
    throw Error(std::string(method_name(m)) + " does not answer from a cube map");
  CubeQuery q;
  q.method = m;
  q.proxy = settings.proxy;
  q.iterations = settings.iterations;
  if (settings.proxy == ProbeProxy::kSphere) {
    q.proxy_centre = sphere.center;
    q.proxy_radius = settings.proxy_scale * sphere.radius;
  } else {
    q.proxy_centre = box.center();
    q.proxy_half_extent = 0.5 * settings.proxy_scale * box.extent();
  }
  return q;
}

void fill_cube_query(const CubeQuery& query, device::CubeBlock& block) {
  block.lookup =
      glm::uvec4(uint32_t(query.method), uint32_t(query.proxy), uint32_t(query.iterations), 0u);
  block.proxy_centre_size = glm::vec4(glm::vec3(query.proxy_centre), float(query.proxy_radius));
  block.proxy_half_extent = glm::vec4(glm::vec3(query.proxy_half_extent), 0.0f);
}

}  // namespace occam
