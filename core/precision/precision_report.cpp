#include "precision/precision_report.h"

#include <fmt/format.h>

#include "cameras/image_pole.h"
#include "cameras/registry.h"
#include "precision/stiff_cases.h"

namespace occam {

std::string over_budget(const FloatPrecision& r, int width) {
  const double pixel_budget = Float32Budget::pixel(width);
  std::vector<std::string> over;
  if (r.non_finite > 0) over.push_back("non-finite");
  // Over budget at the p99 is a float32 failure; at the worst sample only, a handful of points
  // on a discontinuity of the image (a graph's split seam) that rounding moves across it.
  if (r.pixel_p99 > pixel_budget)
    over.push_back("pixel");
  else if (r.pixel.value > pixel_budget)
    over.push_back("pixel (worst only)");
  if (r.depth.value > Float32Budget::kRelative) over.push_back("depth");
  if (r.position.value > Float32Budget::kRelative) over.push_back("position");
  if (r.speed.value > Float32Budget::kSpeed) over.push_back("speed");
  std::string s;
  for (const std::string& o : over) s += (s.empty() ? "" : ", ") + o;
  return s;
}

std::vector<PrecisionRow> measure_precision_table(size_t samples, uint64_t seed) {
  std::vector<PrecisionRow> rows;
  for (const CameraEntry& entry : camera_registry()) {
    for (const NamedParams& set : precision_parameter_sets(entry))
      for (const StiffCase& c : stiff_cases(entry, set.params, samples, seed)) {
        PrecisionRow row{std::string(entry.name), set.name, c.axis, c.value, {}, c.error};
        if (c.error.empty()) {
          const auto cam_d = make_camera<double>(entry, c.params);
          const auto cam_f = make_camera<float>(entry, c.params);
          row.result = measure_float_precision(*cam_d, *cam_f, c.samples, c.camera_position);
          row.width = cam_d->width();
          row.pieces = cam_d->capture_passes();
          row.orthographic_axis = cam_d->caps().orthographic_axis;
          // Where the worst point lay before its displacement: its reference pinhole's radius.
          if (const auto* with_pole = dynamic_cast<const HasImagePole<double>*>(cam_d.get()))
            row.worst_pixel_from_pole =
                with_pole
                    ->undistort(glm::length(row.result.pixel.pixel - with_pole->pole_pixel()),
                                row.result.pixel.depth)
                    .value_or(-1.0);
        }
        rows.push_back(std::move(row));
      }
  }
  return rows;
}

namespace {

std::string at(const WorstError& e) {
  return fmt::format("{:.1e} at ({:.1f}, {:.1f}), depth {:.3g}", e.value, e.pixel.x, e.pixel.y,
                     e.depth);
}

}  // namespace

std::string precision_markdown(const std::vector<PrecisionRow>& rows) {
  std::string s =
      "| camera | set | axis | value | measured | domain disagree | non-finite | pixel max (where) "
      "| pixel p99 | depth rel. max | position rel. max | speed rel. max | over budget |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const PrecisionRow& r : rows) {
    const FloatPrecision& p = r.result;
    if (!r.refused.empty()) {
      s += fmt::format("| {} | {} | {} | {} | refused: {} |||||||||\n", r.camera, r.parameter_set,
                       r.axis, r.value, r.refused);
      continue;
    }
    const std::string over = over_budget(p, r.width);
    s += fmt::format(
        "| {} | {} | {} | {} | {}/{} | {} | {} | {} | {:.1e} | {:.1e} | {:.1e} | {:.1e} | {} |\n",
        r.camera, r.parameter_set, r.axis, r.value, p.measured, p.samples, p.domain_disagreements,
        p.non_finite, at(p.pixel), p.pixel_p99, p.depth.value, p.position.value, p.speed.value,
        over.empty() ? "-" : over);
  }
  return s;
}

std::string precision_csv(const std::vector<PrecisionRow>& rows) {
  std::string s =
      "camera,set,axis,value,samples,measured,domain_disagreements,non_finite,pixel_max,"
      "pixel_max_x,pixel_max_y,pixel_max_depth,pixel_p99,depth_rel_max,position_rel_max,"
      "speed_rel_max\n";
  for (const PrecisionRow& r : rows) {
    const FloatPrecision& p = r.result;
    s += fmt::format(
        "{},{},{},\"{}\",{},{},{},{},{:.6e},{:.3f},{:.3f},{:.6e},{:.6e},{:.6e},{:.6e},"
        "{:.6e}\n",
        r.camera, r.parameter_set, r.axis, r.value, p.samples, p.measured, p.domain_disagreements,
        p.non_finite, p.pixel.value, p.pixel.pixel.x, p.pixel.pixel.y, p.pixel.depth, p.pixel_p99,
        p.depth.value, p.position.value, p.speed.value);
  }
  return s;
}

}  // namespace occam
