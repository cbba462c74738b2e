#pragma once
// Which answers to rays whose truth is hidden from the impostor centre come from behind the
// occluder too (docs/metrics.md, hidden coverage). A hit on the occluder can lie within the hit
// tolerance of a point it hides by less than that: a camera that stores no hidden sample would
// be credited for it. An answer counts only where it is hidden from the centre itself, or lies on
// the truth's own surface (the truth's object and triangle).
#include <cstdint>
#include <span>
#include <vector>

#include "intersect/method.h"
#include "math/ray.h"
#include "metrics/reference_set.h"
#include "scene/scene.h"

namespace occam {

struct TexelSource;

struct HiddenCredit {
  // Per ray, traced where the truth is hidden and the method hits (0 elsewhere): the distance from
  // the centre to the first surface toward the method's hit, and whether that hides the hit.
  std::vector<double> answer_first_surface;
  std::vector<uint8_t> answer_hidden;
  // Per ray: the method's texel holds the truth's object and triangle (0 where either misses).
  std::vector<uint8_t> same_surface;

  bool credited(size_t ray) const { return answer_hidden[ray] || same_surface[ray]; }
};

HiddenCredit hidden_credit(const ReferenceSet& reference, const Scene& scene,
                           std::span<const Hit> truth, std::span<const RayOutcome> outcomes,
                           const TexelSource& texels);

}  // namespace occam
