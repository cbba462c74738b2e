#include "intersect/method.h"

#include <fmt/format.h>

#include "util/suggest.h"

namespace occam {

std::string_view method_name(Method m) {
  switch (m) {
    case Method::kBillboard:
      return "billboard";
    case Method::kEnvmap:
      return "envmap";
    case Method::kLinearBinary:
      return "linear_binary";
    case Method::kDda:
      return "dda";
    case Method::kCurve:
      return "curve";
    case Method::kHierarchical:
      return "hierarchical";
  }
  return "?";
}

std::string_view method_description(Method m) {
  switch (m) {
    case Method::kBillboard:
      return "the ray against a plane through the object's centre facing the impostor camera; "
             "one texel read";
    case Method::kEnvmap:
      return "a cube map around the reflector's centre, looked up by direction (no parallax)";
    case Method::kLinearBinary:
      return "fixed steps along the ray's bounded stretch, as many as its image's chord needs at "
             "stride_px, then bisection of the first crossing";
    case Method::kDda:
      return "perspective-correct DDA over every texel on the image line of each projective "
             "piece (perspective_dda cameras only: pinhole, orthographic, graph)";
    case Method::kCurve:
      return "steps of stride_px along the ray's image, by the camera's ray_speed, then bisection "
             "of the first crossing; any camera";
    case Method::kHierarchical:
      return "on perspective_dda cameras (pinhole, orthographic, graph): walks the min-max pyramid"
             " coarse to fine along each projective piece's image line, skipping empty cells and "
             "cells the ray's depth interval cannot meet (on the graph camera's later frusta, "
             "whose depth is not affine in w, empty cells only), and runs curve's crossing test "
             "and bisection at the texels, and at each texel's exit the test for a crossing past "
             "its last probe; it finds every hit curve finds, at the same t or at a crossing curve"
             " stepped over. On cameras that bound a ray's stretches (stretch_bound: the SPOC) it "
             "walks the ray stretch by stretch, coarse to fine, skipping every stretch whose image"
             " box and depth interval cannot meet the pyramid's min-max under it, and runs curve's"
             " steps over the finest, probing both ends of every texel there; the same guarantee. "
             "Cameras with neither (a curved-ray plugin without the hook, such as a fisheye) fall "
             "back to curve's own samples tested in groups against the pyramid's min: the hits and"
             " t of curve, without O(log N) work";
  }
  return "?";
}

Method parse_method(std::string_view name, const SourceLocation& where) {
  std::vector<std::string> names;
  for (Method m : kAllMethods) {
    if (method_name(m) == name) return m;
    names.emplace_back(method_name(m));
  }
  throw Error(where, fmt::format("unknown intersection method '{}'{}; expected one of: {}", name,
                                 did_you_mean(std::string(name), names), join(names, ", ")));
}

bool method_supports(Method m, const CameraCaps& caps, std::string* why) {
  if (m == Method::kDda && !caps.perspective_dda) {
    if (why)
      *why =
          "dda needs a camera under which world lines image to lines, piece by piece, with "
          "1/w affine along them (perspective_dda), like the pinhole, orthographic or graph "
          "camera";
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
  switch (r) {
    case EndReason::kHit:
      return "hit";
    case EndReason::kLeftImage:
      return "left_image";
    case EndReason::kOutOfSteps:
      return "out_of_steps";
    case EndReason::kOutsideDomain:
      return "outside_domain";
    case EndReason::kRejected:
      return "rejected";
    case EndReason::kMissedBounds:
      return "missed_bounds";
  }
  return "?";
}

}  // namespace occam
