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
          "1/w affine along them (perspective_dda), like the pinhole or the graph camera";
    return false;
  }
  return true;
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
