#pragma once
// CPU reference of the search methods: the text the Vulkan kernels are held to. Float, like the
// GPU, so the two differ only by arithmetic order.
#include <span>

#include "intersect/impostor_target.h"
#include "intersect/intersect_params.h"
#include "intersect/method.h"
#include "math/ray.h"

namespace occam {

// The search over the target's stored impostor in the precision of `camera`: the target's own
// camera for float, or its double twin, which measures what float32 arithmetic costs each
// method (docs/precision.md). The stored depths are float either way.
template <typename T>
BasicRayOutcome<T> intersect_cpu_in(Method method, const ImpostorTarget& target,
                                    const Camera<T>& camera, const IntersectParams& params,
                                    const Ray& ray);

// One ray (unit direction). Method::kEnvmap is answered by EnvironmentMap, not here.
RayOutcome intersect_cpu(Method method, const ImpostorTarget& target, const IntersectParams& params,
                         const Ray& ray);

// All rays over all cores, each packet of rays by the search compiled for the camera's class
// where its registry entry has one (intersect/kernel_search.h), else through the contract;
// returns the wall-clock milliseconds the batch took.
double intersect_cpu(Method method, const ImpostorTarget& target, const IntersectParams& params,
                     std::span<const Ray> rays, std::span<RayOutcome> out);

// The rays on the calling thread through the camera contract (ContractCameraText), whatever
// the camera's class: what the compiled search is held to.
void intersect_cpu_through_contract(Method method, const ImpostorTarget& target,
                                    const IntersectParams& params, std::span<const Ray> rays,
                                    std::span<RayOutcome> out);

}  // namespace occam
