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
       "eye: near 1e-4 fails for every camera, and a far plane at 1e6 fails where the image "
       "position depends on absolute lateral offsets (orthographic). Fix: camera-relative "
       "coordinates (subtract the eye in double before rounding). Placement never asks for it: "
       "it puts near at 1e-3 bounding radii or more (impostor/placement.cpp), where the budget "
       "holds."},
      {"offset, not rebased",
       "The same rounding at the object's distance from the origin: at 1e4 the pixel error "
       "passes 0.05 px, at 1e6 it is 10 px or more, and the graph camera refuses to build at "
       "1e6 even in double, because its frusta's planes are normalized in world coordinates. "
       "The fix is done: every object is rebased to its bounding sphere's centre in double when "
       "it loads (scene/mesh_import.cpp), so inside occam the offset is 0 and the scale rows "
       "apply."},
      {"beside the pole (px)",
       "The linear profile's displacement does not vanish at the pole, so the image is "
       "discontinuous there: a point r px from the pole moves D g px along its direction from "
       "the pole, and below about 1e-3 px float32 cannot tell that direction (pixel coordinates "
       "near 128 have a spacing of 1.5e-5 px). The error is the profile's, not the arithmetic's: "
       "the bump profile, continuous at the pole, stays within budget at 1e-9 px."},
      {"beside a plane (depth)",
       "Ray speed jumps where a polyline turns, and a point within rounding of the plane can be "
       "taken for either side; a step sized from the other side's speed is still a valid step. "
       "Pixels and depths stay within budget except at the split seam (below)."},
      {"seam",
       "The default graph's split seam (the image's middle column) is a discontinuity: its halves "
       "bend toward different eyes, so a point within rounding of the split plane images on either "
       "side, up to several pixels and a depth step apart. Only those few points go over "
       "(p99 stays below 1e-4 px); the split_bend set, whose halves join continuously, has none."},
  };
  return c;
}

}  // namespace

bool on_graph_seam(const PrecisionRow& r) {
  return r.camera == "graph" && r.refused.empty() &&
         r.result.pixel_p99 <= Float32Budget::pixel(r.width) &&
         std::abs(r.result.pixel.pixel.x - 0.5 * r.width) < 1.0;
}

bool float32_enough(const PrecisionRow& r) {
  return r.refused.empty() && over_budget(r.result, r.width).empty();
}

std::string finding_axis(const PrecisionRow& r) {
  return on_graph_seam(r) ? "seam" : r.axis;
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
    s += fmt::format("- **{}**: ", axis == "seam" ? "graph split seam" : axis);
    std::vector<std::string> items;
    for (const PrecisionRow* r : over) {
      // The seam is met on several axes: name the row's own.
      const std::string where = (axis == "seam" ? r->axis + " " : "") + r->value;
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
