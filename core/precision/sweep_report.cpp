// The sampled sweep's Markdown and CSV forms (precision/sampled_sweep.h).
#include <fmt/format.h>

#include "precision/sampled_sweep.h"

namespace occam {
namespace {

std::string three(const Quantiles& q) {
  return fmt::format("{:.1e} / {:.1e} / {:.1e}", q.p50, q.p99, q.max);
}

}  // namespace

std::string sweep_markdown(const std::vector<SweepBand>& bands) {
  std::string s =
      "| camera | set | region | band | placements | over budget | refused | points | domain "
      "disagree | non-finite | pixel p50 / p99 / max | depth rel. p50 / p99 / max | position rel. "
      "p50 / p99 / max |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const SweepBand& b : bands)
    s += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                     b.camera, b.parameter_set, b.region, b.band, b.placements, b.over, b.refused,
                     b.points, b.domain_disagreements, b.non_finite, three(b.pixel), three(b.depth),
                     three(b.position));
  return s;
}

std::string sweep_csv(const std::vector<SweepBand>& bands) {
  std::string s =
      "camera,set,region,band,placements,over_budget,refused,points,domain_disagreements,"
      "non_finite,pixel_p50,pixel_p99,pixel_max,depth_rel_p50,depth_rel_p99,depth_rel_max,"
      "position_rel_p50,position_rel_p99,position_rel_max\n";
  for (const SweepBand& b : bands)
    s += fmt::format(
        "{},{},\"{}\",\"{}\",{},{},{},{},{},{},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},{:.6e},"
        "{:.6e},{:.6e}\n",
        b.camera, b.parameter_set, b.region, b.band, b.placements, b.over, b.refused, b.points,
        b.domain_disagreements, b.non_finite, b.pixel.p50, b.pixel.p99, b.pixel.max, b.depth.p50,
        b.depth.p99, b.depth.max, b.position.p50, b.position.p99, b.position.max);
  return s;
}

}  // namespace occam
