#include "precision/precision_findings.h"

#include <cmath>
#include <map>

#include <fmt/format.h>

namespace occam {
namespace {

// Why an axis goes over budget and what fixes it, from the arithmetic of each case.
const std::map<std::string, std::string>& causes() {
  static const std::map<std::string, std::string> c = {
      {"depth range",
       "World coordinates rounded to float keep about 6e-8 of their magnitude, so a point 1e-4 "
       "from an eye that sits 3 units from the origin keeps only 3 digits of its offset from the "
       "eye: near 1e-4 fails for every camera, and so do 1e-3 and 1e-2 (a point at a fraction f "
       "of the eye's distance from the origin keeps its offset to about 6e-8 / f: the budget "
       "holds from f = 0.1, near 0.3 here); a far plane at 1e6 fails where the image position "
       "depends on absolute lateral offsets (orthographic). Fix: camera-relative coordinates "
       "(subtract the eye in double before rounding). Placement puts near at (distance - 1.05) "
       "bounding radii (impostor/placement.cpp): 1.95 here, but 0.01 of the eye's distance at "
       "its closest (1.06 radii), where the sampled sweep's near-the-eye limit applies."},
      {"offset, not rebased",
       "The same rounding at the object's distance from the origin: at 1e4 the pixel error "
       "passes 0.05 px, at 1e6 it is 10 px or more. (The graph camera builds its frusta around "
       "its root eye, so it builds at every offset; built in world coordinates it refused at "
       "1e6 here, and at 1e4 in some placements.) The fix is done: every object is rebased to its "
       "bounding sphere's centre in double when "
       "it loads (scene/mesh_import.cpp), so inside occam the offset is 0 and the scale rows "
       "apply."},
      {"beside the pole (px)",
       "The linear profile's displacement does not vanish at the pole, so the image is "
       "discontinuous there: a point r px from the pole moves D g px along its direction from "
       "the pole, and float32 knows that direction only to its resolution rho there (about "
       "1.5e-5 px near pixel 128, more on larger images): inside r* = |D| rho / budget px the "
       "error passes the budget. r* grows with the displacement and the resolution (0.02 px "
       "here; the sampled sweep measures it by thresholds). The error is the profile's, not the "
       "arithmetic's: the bump profile, continuous at the pole, stays within budget at 1e-9 px."},
      {"beside a plane (depth)",
       "Ray speed jumps where a polyline turns, and a point within rounding of the plane can be "
       "taken for either side; a step sized from the other side's speed is still a valid step. "
       "Pixels and depths stay within budget except at the split seam (below)."},
      {"pole",
       "The row's worst point lies within a pixel of a linear SPOC's pole, inside its pole "
       "threshold (beside the pole, above); the rest of its sample is within budget."},
      {"seam",
       "The default graph's split seam (the image's middle column) is a discontinuity: its halves "
       "bend toward different eyes, so a point within rounding of the split plane images on either "
       "side, up to several pixels and a depth step apart. Only those few points go over "
       "(p99 stays below 1e-4 px). The camera decides sides as finely as float can (the frustum "
       "a point lies deepest in; a pixel's side of the split's line in the image), so only points "
       "within a few float resolutions of the seam are left to it (the sampled sweep's seam "
       "bands)."},
  };
  return c;
}

}  // namespace

bool on_piece_seam(const PrecisionRow& r) {
  return r.pieces > 1 && r.refused.empty() && r.result.pixel_p99 <= Float32Budget::pixel(r.width) &&
         std::abs(r.result.pixel.pixel.x - 0.5 * r.width) < 1.0;
}

bool beside_pole(const PrecisionRow& r) {
  return r.refused.empty() && r.worst_pixel_from_pole >= 0 && r.worst_pixel_from_pole < 1.0 &&
         r.result.pixel_p99 <= Float32Budget::pixel(r.width) &&
         r.result.pixel.value > Float32Budget::pixel(r.width) && r.axis != "beside the pole (px)";
}

bool float32_enough(const PrecisionRow& r) {
  return r.refused.empty() && over_budget(r.result, r.width).empty();
}

std::string finding_axis(const PrecisionRow& r) {
  return on_piece_seam(r) ? "seam" : beside_pole(r) ? "pole" : r.axis;
}

std::string precision_findings(const std::vector<PrecisionRow>& rows) {
  size_t non_finite = 0, within = 0;
  std::map<std::string, std::vector<const PrecisionRow*>> over_by_axis;
  for (const PrecisionRow& r : rows) {
    non_finite += r.result.non_finite;
    if (float32_enough(r)) {
      ++within;
      continue;
    }
    over_by_axis[finding_axis(r)].push_back(&r);
  }
  std::string s = fmt::format(
      "- **{} non-finite values** in {} rows ({} samples each). {} rows are within the float32 "
      "budget.\n",
      non_finite, rows.size(), rows.empty() ? 0 : rows.front().result.samples, within);
  for (const auto& [axis, over] : over_by_axis) {
    s += fmt::format("- **{}**: ", axis == "seam"   ? "graph split seam"
                                   : axis == "pole" ? "a sample point at the pole"
                                                    : axis);
    std::vector<std::string> items;
    for (const PrecisionRow* r : over) {
      // The seam and the pole are met on several axes: name the row's own.
      const std::string where = (axis == "seam" || axis == "pole" ? r->axis + " " : "") + r->value;
      items.push_back(
          r->refused.empty()
              ? fmt::format("{}/{} at {} ({}; worst pixel {:.1e} px)", r->camera, r->parameter_set,
                            where, over_budget(r->result, r->width), r->result.pixel.value)
              : fmt::format("{}/{} at {} (refused)", r->camera, r->parameter_set, where));
    }
    for (size_t i = 0; i < items.size(); ++i) s += (i ? "; " : "") + items[i];
    const auto cause = causes().find(axis);
    s +=
        ". " + (cause != causes().end() ? cause->second : std::string("No cause recorded.")) + "\n";
  }
  return s;
}

}  // namespace occam
