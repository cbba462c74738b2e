#include "intersect/cpu_intersect.h"

#include <chrono>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "intersect/search.h"

namespace occam {

template <typename T>
BasicRayOutcome<T> intersect_cpu_in(Method method, const ImpostorTarget& target,
                                    const Camera<T>& camera, const IntersectParams& params,
                                    const Ray& ray) {
  if (method == Method::kEnvmap)
    throw Error(std::string("intersect_cpu cannot answer method ") +
                std::string(method_name(method)));
  return device_math::ImpostorSearch<T>(target, camera, params).run(method, ray);
}
template BasicRayOutcome<float> intersect_cpu_in(Method, const ImpostorTarget&,
                                                 const Camera<float>&, const IntersectParams&,
                                                 const Ray&);
template BasicRayOutcome<double> intersect_cpu_in(Method, const ImpostorTarget&,
                                                  const Camera<double>&, const IntersectParams&,
                                                  const Ray&);

RayOutcome intersect_cpu(Method method, const ImpostorTarget& target, const IntersectParams& params,
                         const Ray& ray) {
  return intersect_cpu_in(method, target, target.camera, params, ray);
}

double intersect_cpu(Method method, const ImpostorTarget& target, const IntersectParams& params,
                     std::span<const Ray> rays, std::span<RayOutcome> out) {
  std::string why;
  if (!method_supports(method, target.camera.caps(), &why))
    throw Error(std::string(method_name(method)) + " on camera '" +
                std::string(target.camera.name()) + "': " + why);
  const auto start = std::chrono::steady_clock::now();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 256),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i)
                        out[i] = intersect_cpu(method, target, params, rays[i]);
                    });
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

void set_billboard_plane(ImpostorTarget& target) {
  const glm::vec2 centre(0.5f * float(target.camera.width()), 0.5f * float(target.camera.height()));
  const float n = target.camera.near_depth();
  const auto a = target.camera.unproject(centre, n), b = target.camera.unproject(centre, n + 1.0f);
  const glm::vec3 axis = a && b ? glm::normalize(*b - *a) : glm::vec3(0, 0, 1);
  target.billboard_normal = -axis;
  target.billboard_offset = glm::dot(target.billboard_normal, glm::vec3(target.bounds.center));
}

}  // namespace occam
