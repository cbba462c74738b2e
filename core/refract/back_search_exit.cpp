#include "refract/back_search_exit.h"

#include "intersect/cpu_intersect.h"
#include "refract/image_space_exit.h"

namespace occam {

IntersectParams back_search_params() {
  IntersectParams p;
  p.stride_px = 1.0f;
  p.max_steps = 4096;
  p.refine_steps = 16;
  p.thickness = 2.0f;  // bounding radii of the glass
  return p;
}

ExitRays back_search_exit_rays(const GlassSurface& glass, const GlassFaceMap& back, const Eye& eye,
                               int resolution, double index, const IntersectParams& params) {
  return image_space_exit_rays(
      glass, eye, resolution, index, 0, [&](const InsideRay& r) -> std::optional<ExitEstimate> {
        const double gap = 1e-5 * std::max(1.0, glm::length(r.from));
        const RayOutcome found = intersect_cpu(Method::kLinearBinary, back.target(), params,
                                               Ray{r.from + gap * r.direction, r.direction});
        if (!found.hit() || !back.image().covered(found.texel)) return std::nullopt;
        return ExitEstimate{
            glm::dvec3(found.position),
            glm::normalize(glm::dvec3(glm::vec3(back.image().normal[found.texel])))};
      });
}

}  // namespace occam
