// What the sampled sweep says (precision/sampled_sweep.h): the limits float32 meets over each
// camera's parameter space, each with its cause, and the bands that go over under each.
#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "precision/sampled_sweep.h"

namespace occam {
namespace {

constexpr const char* kNearEyeLimit = "near the eye";
constexpr const char* kOffsetLimit = "offset, not rebased";
constexpr const char* kPoleLimit = "the linear SPOC's pole";
constexpr const char* kSeamLimit = "within float resolution of a seam";
constexpr const char* kBentDepthLimit = "a bent leg grazing its bend plane (rare)";
constexpr const char* kResolutionLimit = "coarser than float resolves";

bool band_at_most(const SweepBand& b, double value) {
  return std::stod(b.band) <= value * (1 + 1e-9);
}

// A camera's own pole jump: its pole is over budget a pole threshold out.
bool has_pole_jump(const SweepBand& b, const std::vector<SweepBand>& all) {
  return std::any_of(all.begin(), all.end(), [&](const SweepBand& o) {
    return o.camera == b.camera && o.parameter_set == b.parameter_set &&
           o.region == kPoleThresholds && o.band == "1" && o.over > 0;
  });
}

bool bends(const SweepBand& b, const std::vector<SweepBand>& all) {
  return std::any_of(all.begin(), all.end(), [&](const SweepBand& o) {
    return o.camera == b.camera && o.parameter_set == b.parameter_set && o.region == kPlane;
  });
}

}  // namespace

std::vector<std::pair<std::string, std::string>> sweep_limits() {
  return {
      {kNearEyeLimit,
       "World coordinates in float keep about 6e-8 of their magnitude, and the eye sits its "
       "distance from the origin: a point at a fraction f of that distance in front of it keeps "
       "its offset from the eye to about 6e-8 / f. At f = 1e-3 that is 6e-5 relative, and 6e-5 "
       "rad is 0.1 px or more at a focal length of 2000 px; at 1e-2, 6e-6, at the budget's edge. "
       "The budget holds from about 0.1 of the eye's distance. Placement puts near at "
       "(distance - 1.05) radii, 0.01 of the eye's distance at the closest placement (1.06 "
       "radii), so the closest placements' nearest points sit at this limit."},
      {kOffsetLimit,
       "The same rounding at the object's distance from the origin; rebasing every object to "
       "its bounding sphere's centre when it loads (scene/mesh_import.cpp) keeps occam's runs at "
       "offset 0. The graph camera now builds at every offset sampled (its frusta are built "
       "around the root eye)."},
      {kPoleLimit,
       "The linear profile displaces every point by D g along its direction from the pole, so "
       "its image jumps by 2 D g across the pole. Float knows that direction to its resolution "
       "rho at the pole (float_resolution_px: half an ulp of the point's coordinates carried "
       "into the image, plus half an ulp of the pixel coordinates) over the radius r, so a point "
       "r px out moves D g rho / r px: over the pixel budget inside r* = |D| rho / budget, the "
       "pole threshold, which grows with the displacement and the resolution (D is in pixels, "
       "and so is rho). Bands in thresholds measure it; the view bands of a linear SPOC hold "
       "the points their random pixels put inside r*. The bump profile is continuous at its "
       "pole and has no threshold."},
      {kSeamLimit,
       "The graph camera's image is discontinuous across a split seam wherever its halves bend "
       "toward different eyes (the default graph everywhere beyond its first bend plane, "
       "split_bend beyond its bend plane): float and double place a point within rounding of the "
       "seam on different sides, and the answers differ by the jump. The camera now decides the "
       "side as exactly as float allows: a point goes to the frustum it lies deepest in (not the "
       "first one within rounding, which took points a thousandth of a pixel into a neighbour), "
       "and a pixel's ray to the side of the split's line in the image, computed in double when "
       "the graph is built (not the sign of the leg's direction, some 1e-7 fx px uncertain). So "
       "the jump is left only within a few float resolutions of the seam: bands in float "
       "resolutions (float_resolution_px) measure it, and bands in pixels meet it wherever "
       "their offset is below the placement's resolution (large images, narrow views, far "
       "placements)."},
      {kResolutionLimit,
       "Float32 cannot do better than its own resolution: half an ulp of each of a point's "
       "coordinates, carried into the image by the camera's speed there, plus half an ulp of "
       "the pixel coordinates (float_resolution_px), and for depths and positions the same "
       "share of the point's distance from the eye. Where that resolution is a quarter of the "
       "budget or more (narrow fields of view on large images, where a pixel is a small angle; "
       "points close to the eye against its distance from the origin; seams within ten "
       "resolutions), the placement goes over by rounding alone. Bands whose every "
       "over-budget placement is so are listed here."},
      {kBentDepthLimit,
       "In the widest views (160 degrees and more) the root leg counts in z, so points at the "
       "image's edge whose polyline is within the depth range lie far out (a root ray 84 "
       "degrees off axis meets split_bend's bend plane some 200 radii out) and their bent leg "
       "runs within a degree of the bend plane. Its crossing is ill-conditioned there: float's "
       "rounding of the plane (6e-8 rad) moves it by about |x| u / angle along the leg, and "
       "float's depth by up to 2e-4 relative (half of it from the block's rounding alone, half "
       "from float arithmetic), the pixel beside the plane by up to 2e-2 px, with the position "
       "within budget. Geometry, not a wrong frustum: float and double pick the same one."},
  };
}

std::string sweep_limit(const SweepBand& b, const std::vector<SweepBand>& all) {
  if (b.region == kNearEye && band_at_most(b, 1e-2)) return kNearEyeLimit;
  if (b.region == kOffset) return kOffsetLimit;
  if (b.region == kPole || (b.region == kPoleThresholds && band_at_most(b, 10.0)))
    return kPoleLimit;
  if (b.region.rfind("view", 0) == 0 && has_pole_jump(b, all)) return kPoleLimit;
  if ((b.region == kSeam && band_at_most(b, 1e-4)) ||
      (b.region == kSeamResolutions && band_at_most(b, 10.0)))
    return kSeamLimit;
  if (b.over > 0 && b.over == b.over_unresolved) return kResolutionLimit;
  if (b.over > 0 && bends(b, all) && !b.over_position && b.pixel.max < 0.05) return kBentDepthLimit;
  return "";
}

std::string sweep_findings(const std::vector<SweepBand>& bands) {
  size_t placements = 0, points = 0, non_finite = 0, over = 0, unexplained = 0;
  std::map<std::string, std::vector<const SweepBand*>> by_limit;
  for (const SweepBand& b : bands) {
    points += b.points;
    non_finite += b.non_finite;
    if (b.region == "view: height (px)" || b.region == kOffset) placements += b.placements;
    if (b.over == 0) continue;
    ++over;
    const std::string limit = sweep_limit(b, bands);
    if (limit.empty()) ++unexplained;
    by_limit[limit.empty() ? "no limit recorded" : limit].push_back(&b);
  }
  std::string s = fmt::format(
      "- **{} non-finite values** over {} placements and {} points in {} bands; {} bands have a "
      "placement over budget, {} of them under no limit below.\n",
      non_finite, placements, points, bands.size(), over, unexplained);
  for (const auto& [name, cause] : sweep_limits()) {
    const auto it = by_limit.find(name);
    if (it == by_limit.end()) continue;
    s += fmt::format("- **{}**: ", name);
    for (size_t i = 0; i < it->second.size(); ++i) {
      const SweepBand& b = *it->second[i];
      s += fmt::format(
          "{}{}/{} {} {} ({} of {} placements; pixel p99 {:.1e} px, max {:.1e}; depth "
          "max {:.1e}; position max {:.1e})",
          i ? "; " : "", b.camera, b.parameter_set, b.region, b.band, b.over, b.placements,
          b.pixel.p99, b.pixel.max, b.depth.max, b.position.max);
    }
    s += ". " + cause + "\n";
  }
  if (const auto it = by_limit.find("no limit recorded"); it != by_limit.end())
    for (const SweepBand* b : it->second)
      s += fmt::format("- **no limit recorded**: {}/{} {} {} ({} of {} placements over)\n",
                       b->camera, b->parameter_set, b->region, b->band, b->over, b->placements);
  return s;
}

}  // namespace occam
