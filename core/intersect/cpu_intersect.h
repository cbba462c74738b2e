#pragma once
// CPU reference of the search methods: the text the Vulkan kernels are held to. Float, like the
// GPU, so the two differ only by arithmetic order.
#include <span>

#include "groundtruth/ray.h"
#include "intersect/impostor_target.h"
#include "intersect/method.h"

namespace occam {

// One ray (unit direction). Method::kEnvmap is answered by EnvironmentMap, not here.
RayOutcome intersect_cpu(Method method, const ImpostorTarget& target, const IntersectParams& params,
                         const Ray& ray);

// All rays over all cores; returns the wall-clock milliseconds the batch took.
double intersect_cpu(Method method, const ImpostorTarget& target, const IntersectParams& params,
                     std::span<const Ray> rays, std::span<RayOutcome> out);

}  // namespace occam
