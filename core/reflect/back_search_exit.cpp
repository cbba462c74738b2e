#include "reflect/back_search_exit.h"

#include "intersect/cpu_intersect.h"
#include "reflect/image_space_exit.h"

namespace occam {

IntersectParams back_search_params() {
  IntersectParams p;
  p.stride_px = 1.0f;
  p.max_steps = 4096;
  p.refine_steps = 16;
  p.thickness = 2.0f;  // bounding radii of the glass
  return p;
}

ExitRays back_search_exit_rays(const GlassSurface& glass, const BackFaceMap& map, const Eye& eye,
                               int resolution, double index, const IntersectParams& params) {
  return image_space_exit_rays(glass, map, eye, resolution, index,
                               [&](const glm::dvec3& entry, const glm::dvec3&, const glm::dvec3&,
                                   const glm::dvec3& inside) -> std::optional<ExitEstimate> {
                                 const double gap = 1e-5 * std::max(1.0, glm::length(entry));
                                 const RayOutcome found =
                                     intersect_cpu(Method::kLinearBinary, *map.target, params,
                                                   Ray{entry + gap * inside, inside});
                                 if (!found.hit()) return std::nullopt;
                                 return ExitEstimate{glm::dvec3(found.position), found.texel};
                               });
}

}  // namespace occam
