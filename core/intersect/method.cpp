#include "intersect/method.h"

#include <fmt/format.h>

#include "util/name_table.h"

namespace occam {

namespace {

constexpr NameTable<Method, 9> kMethodNames = {{{Method::kBillboard, "billboard"},
                                                {Method::kEnvmap, "envmap"},
                                                {Method::kLinearBinary, "linear_binary"},
                                                {Method::kDda, "dda"},
                                                {Method::kCurve, "curve"},
                                                {Method::kHierarchical, "hierarchical"},
                                                {Method::kParallaxCube, "parallax_cube"},
                                                {Method::kDistanceImpostor, "distance_impostor"},
                                                {Method::kSsr, "ssr"}}};
static_assert(kMethodNames.size() == kAllMethods.size(), "a method without a name");
static_assert(device::kDistanceMarchSteps == 16, "distance_impostor's description counts them");

constexpr NameTable<EndReason, 6> kEndReasonNames = {{{EndReason::kHit, "hit"},
                                                      {EndReason::kLeftImage, "left_image"},
                                                      {EndReason::kOutOfSteps, "out_of_steps"},
                                                      {EndReason::kOutsideDomain, "outside_domain"},
                                                      {EndReason::kRejected, "rejected"},
                                                      {EndReason::kMissedBounds, "missed_bounds"}}};
static_assert(kEndReasonNames.size() == kEndReasonCount, "an end reason without a name");

}  // namespace

std::string_view method_name(Method m) {
  return name_in(kMethodNames, m);
}

std::string_view method_description(Method m) {
  switch (m) {
    case Method::kBillboard:
      return "the ray against a plane through the object's centre facing the impostor camera; "
             "one texel read";
    case Method::kEnvmap:
      return "a cube map around the reflector's centre, looked up by direction (no parallax)";
    case Method::kSsr:
      return "screen-space reflections: hierarchical's walk of the min-max pyramid of the eye's "
             "own depth buffer (a pinhole at the eye with its field of view and resolution, the "
             "object and the reflector rasterized), as engines march it; a ray that leaves the "
             "screen ends left_image, one that passes behind a front surface by more than "
             "thickness ends rejected, and what the eye cannot see is never answered";
    case Method::kLinearBinary:
      return "fixed steps along the ray's bounded stretch, as many as its image's chord needs at "
             "stride_px, then bisection of the first crossing";
    case Method::kDda:
      return "perspective-correct DDA over every texel on the image line of each projective "
             "piece (cameras that declare perspective_dda only)";
    case Method::kCurve:
      return "steps of stride_px along the ray's image, by the camera's ray_speed, then bisection "
             "of the first crossing; any camera";
    case Method::kHierarchical:
      return "on cameras that declare perspective_dda: walks the min-max pyramid"
             " coarse to fine along each projective piece's image line, skipping empty cells and "
             "cells the ray's depth interval cannot meet (on pieces whose depth is not affine in "
             "w, "
             "empty cells only), and runs curve's crossing test "
             "and bisection at the texels, and at each texel's exit the test for a crossing past "
             "its last probe; it finds every hit curve finds, at the same t or at a crossing curve"
             " stepped over. On cameras that bound a ray's stretches (stretch_bound) it "
             "walks the ray stretch by stretch, coarse to fine, skipping every stretch whose image"
             " box and depth interval cannot meet the pyramid's min-max under it, and runs curve's"
             " steps over the finest, probing both ends of every texel there; the same guarantee. "
             "Cameras with neither (a curved-ray plugin without the hook, such as a fisheye) fall "
             "back to curve's own samples tested in groups against the pyramid's min: the hits and"
             " t of curve, without O(log N) work";
    case Method::kParallaxCube:
      return "envmap's cube map, captured at the probe (the reflector's centre plus "
             "intersect.probe_offset), looked up in the direction from the probe to where the ray "
             "meets a proxy of the object (intersect.proxy: its bounding sphere or box, scaled by "
             "intersect.proxy_scale), as engines correct local reflection probes (Lagarde & "
             "Zanuttini 2012); exact where the object is the proxy and the probe sees the point; "
             "a ray that misses the proxy misses";
    case Method::kDistanceImpostor:
      return "envmap's cube map read as distances from its centre (Szirmay-Kalos et al. 2005): "
             "16 equal steps along the ray, out to the sphere of the farthest stored distance, "
             "find the first pair of points where the ratio of the point's distance to the stored "
             "one crosses 1, then intersect.iterations secant steps inside that pair; answers the "
             "ray point found and the texel it looks up";
  }
  return "?";
}

Method parse_method(std::string_view name, const SourceLocation& where) {
  return value_in(kMethodNames, name, "intersection method", where);
}

bool method_supports(Method m, const CameraCaps& caps, std::string* why) {
  m = searched_as(m);
  if (m == Method::kDda && !caps.perspective_dda) {
    if (why)
      *why =
          "dda needs a camera under which world lines image to lines, piece by piece, with "
          "1/w affine along them (one that declares perspective_dda); this one does not: "
          "curve and hierarchical search any camera";
    return false;
  }
  return true;
}

uint32_t hierarchical_walk(const CameraCaps& caps) {
  if (caps.perspective_dda) return device::kWalkLines;
  return caps.stretch_bound ? device::kWalkStretches : device::kWalkGrouped;
}

std::string_view hierarchical_walk_name(uint32_t walk) {
  switch (walk) {
    case device::kWalkLines:
      return "the pyramid along image lines";
    case device::kWalkStretches:
      return "the pyramid stretch by stretch (stretch_bound)";
    default:
      return "falls back to the grouped march";
  }
}

std::string_view end_reason_name(EndReason r) {
  return name_in(kEndReasonNames, r);
}

}  // namespace occam
