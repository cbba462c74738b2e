#include "metrics/ray_records.h"

#include "io/npy.h"

namespace occam {

void write_ray_records(const std::filesystem::path& dir, const SecondaryRays& rays,
                       std::span<const Hit> truth, std::span<const RayOutcome> outcomes,
                       const ReferenceSet& reference) {
  const char* names[] = {"truth_hit", "truth_x",  "truth_y", "truth_z", "method_hit",   "method_x",
                         "method_y",  "method_z", "in_band", "hidden",  "first_surface"};
  std::vector<NpyColumn> columns;
  for (const char* name : names) columns.push_back({name, std::vector<double>(truth.size(), 0.0)});
  for (size_t i = 0; i < truth.size(); ++i) {
    const glm::dvec3 x = rays.rays[i].origin + truth[i].t * rays.rays[i].direction;
    const glm::dvec3 m(outcomes[i].position);
    const double row[] = {
        double(truth[i].hit()),        truth[i].hit() ? x.x : 0.0,    truth[i].hit() ? x.y : 0.0,
        truth[i].hit() ? x.z : 0.0,    double(outcomes[i].hit()),     outcomes[i].hit() ? m.x : 0.0,
        outcomes[i].hit() ? m.y : 0.0, outcomes[i].hit() ? m.z : 0.0, double(reference.in_band[i]),
        double(reference.hidden[i]),   reference.first_surface[i]};
    for (size_t c = 0; c < columns.size(); ++c) columns[c].values[i] = row[c];
  }
  write_npy_records(dir / "rays.npy", columns);
  std::vector<NpyColumn> texels = {{"covered", {}}, {"depth", {}}};
  for (size_t t = 0; t < reference.image.size(); ++t) {
    texels[0].values.push_back(double(reference.image.covered(t)));
    texels[1].values.push_back(reference.image.depth[t]);
  }
  write_npy_records(dir / "reference.npy", texels);
}

}  // namespace occam
