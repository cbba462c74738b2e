#include "metrics/ray_records.h"

#include "io/npy.h"

namespace occam {

void write_ray_records(const std::filesystem::path& dir, const SecondaryRays& rays,
                       std::span<const Hit> truth, std::span<const RayOutcome> outcomes,
                       std::span<const uint32_t> method_object, const ReferenceSet& reference,
                       const HiddenCredit& credit) {
  const size_t n = truth.size();
  std::vector<uint32_t> pixel(rays.pixel.begin(), rays.pixel.end());
  std::vector<uint32_t> truth_object(n, 0), hit_object(method_object.begin(), method_object.end());
  std::vector<bool> truth_hit(n), method_hit(n), in_band(n), hidden(n), answer_hidden(n),
      same_surface(n);
  std::vector<double> tx(n, 0.0), ty(n, 0.0), tz(n, 0.0), mx(n, 0.0), my(n, 0.0), mz(n, 0.0),
      first_surface(n);
  for (size_t i = 0; i < n; ++i) {
    truth_hit[i] = truth[i].hit();
    method_hit[i] = outcomes[i].hit();
    in_band[i] = reference.in_band[i] != 0;
    hidden[i] = reference.hidden[i] != 0;
    first_surface[i] = reference.first_surface[i];
    answer_hidden[i] = credit.answer_hidden[i] != 0;
    same_surface[i] = credit.same_surface[i] != 0;
    if (truth[i].hit()) {
      truth_object[i] = truth[i].object + 1;
      const glm::dvec3 x = rays.rays[i].origin + truth[i].t * rays.rays[i].direction;
      tx[i] = x.x, ty[i] = x.y, tz[i] = x.z;
    }
    if (outcomes[i].hit()) {
      const glm::dvec3 m(outcomes[i].position);
      mx[i] = m.x, my[i] = m.y, mz[i] = m.z;
    }
  }
  write_npy_records(dir / "rays.npy", {{"pixel", std::move(pixel)},
                                       {"truth_hit", std::move(truth_hit)},
                                       {"truth_x", std::move(tx)},
                                       {"truth_y", std::move(ty)},
                                       {"truth_z", std::move(tz)},
                                       {"truth_object", std::move(truth_object)},
                                       {"method_hit", std::move(method_hit)},
                                       {"method_x", std::move(mx)},
                                       {"method_y", std::move(my)},
                                       {"method_z", std::move(mz)},
                                       {"method_object", std::move(hit_object)},
                                       {"in_band", std::move(in_band)},
                                       {"hidden", std::move(hidden)},
                                       {"first_surface", std::move(first_surface)},
                                       {"answer_first_surface", credit.answer_first_surface},
                                       {"answer_hidden", std::move(answer_hidden)},
                                       {"same_surface", std::move(same_surface)}});
  std::vector<bool> covered(reference.image.size());
  std::vector<double> depth(reference.image.size());
  for (size_t t = 0; t < reference.image.size(); ++t) {
    covered[t] = reference.image.covered(t);
    depth[t] = reference.image.depth[t];
  }
  write_npy_records(dir / "reference.npy",
                    {{"covered", std::move(covered)}, {"depth", std::move(depth)}});
}

}  // namespace occam
