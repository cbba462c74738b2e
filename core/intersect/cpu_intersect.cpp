#include "intersect/cpu_intersect.h"

#include <chrono>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "cameras/registry.h"
#include "intersect/search.h"
#include "util/stopwatch.h"

namespace occam {

template <typename T>
BasicRayOutcome<T> intersect_cpu_in(Method method, const ImpostorTarget& target,
                                    const Camera<T>& camera, const IntersectParams& params,
                                    const Ray& ray) {
  if (!answers_from_impostor(method))
    throw Error(std::string("intersect_cpu cannot answer method ") +
                std::string(method_name(method)));
  using Text = device_math::ContractCameraText<T>;
  return device_math::ImpostorSearch<T, Text>(target, Text(camera), params).run(method, ray);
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

void intersect_cpu_through_contract(Method method, const ImpostorTarget& target,
                                    const IntersectParams& params, std::span<const Ray> rays,
                                    std::span<RayOutcome> out) {
  using Text = device_math::ContractCameraText<float>;
  device_math::ImpostorSearch<float, Text> search(target, Text(target.camera), params);
  for (size_t i = 0; i < rays.size(); ++i) out[i] = search.run(method, rays[i]);
}

double intersect_cpu(Method method, const ImpostorTarget& target, const IntersectParams& params,
                     std::span<const Ray> rays, std::span<RayOutcome> out) {
  std::string why;
  if (!answers_from_impostor(method) || !method_supports(method, target.camera.caps(), &why))
    throw Error(std::string(method_name(method)) + " on camera '" +
                std::string(target.camera.name()) + "': " +
                (why.empty() ? "answered from its own cube map or the eye's buffer, not from a "
                               "depth impostor (searched_as gives ssr's search)"
                             : why));
  if (out.size() < rays.size()) throw Error("intersect_cpu: outcome span shorter than ray span");
  // The search compiled for the camera's class, where its entry has one.
  const auto search_rays = [&]() -> decltype(CameraEntry::search_rays) {
    for (const CameraEntry& e : camera_registry())
      if (e.name == target.camera.name()) return e.search_rays;
    return nullptr;
  }();
  const auto start = std::chrono::steady_clock::now();
  // Packets of consecutive rays: neighbouring eye pixels read neighbouring texels.
  tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 256),
                    [&](const tbb::blocked_range<size_t>& r) {
                      const auto in = rays.subspan(r.begin(), r.size());
                      const auto answers = out.subspan(r.begin(), r.size());
                      if (!search_rays || !search_rays(method, target, params, in, answers))
                        intersect_cpu_through_contract(method, target, params, in, answers);
                    });
  return milliseconds_since(start);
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
