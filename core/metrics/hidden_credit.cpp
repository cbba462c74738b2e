#include "metrics/hidden_credit.h"

#include "metrics/reflection_metrics.h"
#include "metrics/visibility.h"
#include "scene/triangle_offsets.h"
#include "util/error.h"

namespace occam {

HiddenCredit hidden_credit(const ReferenceSet& reference, const Scene& scene,
                           std::span<const Hit> truth, std::span<const RayOutcome> outcomes,
                           const TexelSource& texels) {
  const size_t n = outcomes.size();
  HiddenCredit c;
  c.answer_first_surface.assign(n, 0.0);
  c.answer_hidden.assign(n, 0);
  c.same_surface.assign(n, 0);
  // The truth's triangles index objects' own meshes; a texel's, the scene's merged mesh. Without
  // triangles in the truth no answer is on the truth's triangle.
  const bool by_triangle = reference.options.truth_triangles;
  const std::vector<uint32_t> offsets =
      by_triangle ? triangle_offsets(scene) : std::vector<uint32_t>{};
  std::vector<size_t> traced;  // only the answers a hidden truth point could credit
  std::vector<glm::dvec3> answers;
  for (size_t i = 0; i < n; ++i) {
    if (!truth[i].hit() || !outcomes[i].hit()) continue;
    if (by_triangle) {
      const uint32_t triangle = texels.triangle(outcomes[i].texel);
      c.same_surface[i] = texels.object(outcomes[i].texel) == truth[i].object + 1 &&
                          triangle != TexelSource::kNoTriangle &&
                          triangle == offsets[truth[i].object] + truth[i].triangle;
    }
    if (!reference.hidden[i]) continue;
    traced.push_back(i);
    answers.push_back(glm::dvec3(outcomes[i].position));
  }
  if (answers.empty()) return c;
  if (!reference.tracer)
    throw Error("hidden credit: the reference keeps no tracer to test answers");
  const Visibility seen = visibility_from(*reference.tracer, reference.centre, answers,
                                          kVisibilityEps * reference.bounds.radius);
  for (size_t k = 0; k < traced.size(); ++k) {
    c.answer_first_surface[traced[k]] = seen.first_surface[k];
    c.answer_hidden[traced[k]] = seen.hidden[k];
  }
  return c;
}

}  // namespace occam
