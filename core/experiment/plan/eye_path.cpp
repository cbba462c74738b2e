#include "experiment/plan/eye_path.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "reflect/reflector_setup.h"
#include "util/suggest.h"

namespace occam {
namespace {

// The keys each kind reads besides `kind`; any other path key given with that kind is an error.
const std::map<std::string, std::vector<std::string>>& kind_keys() {
  static const std::map<std::string, std::vector<std::string>> keys = {
      {"none", {}},
      {"orbit", {"frames", "from_deg", "to_deg", "axis"}},
      {"dolly", {"frames", "from_scale", "to_scale"}},
      {"line", {"frames", "end"}},
      {"list", {"positions"}}};
  return keys;
}

std::string kinds_reading(const std::string& name) {
  std::vector<std::string> kinds;
  for (const auto& [kind, names] : kind_keys())
    if (std::find(names.begin(), names.end(), name) != names.end())
      kinds.push_back("\"" + kind + "\"");
  return join(kinds, " or ");
}

// `v` turned by `deg` degrees about the unit `axis` (Rodrigues).
glm::dvec3 rotated(const glm::dvec3& v, const glm::dvec3& axis, double deg) {
  const double a = deg * M_PI / 180.0, c = std::cos(a), s = std::sin(a);
  return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0 - c);
}

// The unit axis of an orbit of the eye offset `offset`. [0, 0, 0] picks the axis perpendicular
// to the offset nearest to world up (world x when the eye is straight above), so that the orbit's
// angle is the eye angle the curves are drawn against; an axis along the offset cannot move it.
glm::dvec3 orbit_axis(const glm::dvec3& given, const glm::dvec3& offset,
                      const SourceLocation& where) {
  const glm::dvec3 v = glm::normalize(offset);
  if (given == glm::dvec3(0.0)) {
    glm::dvec3 a = glm::dvec3(0, 1, 0) - v.y * v;
    if (glm::length(a) < 1e-6) a = glm::dvec3(1, 0, 0) - v.x * v;
    return glm::normalize(a);
  }
  const glm::dvec3 a = glm::normalize(given);
  if (glm::length(glm::cross(a, v)) < 1e-9)
    throw Error(where, fmt::format("key 'axis' of [scene.eye_path] = {} lies along scene.eye's "
                                   "offset from the reflector centre, so the orbit would not "
                                   "move the eye; expected another axis, or [0, 0, 0] for one "
                                   "perpendicular to the offset",
                                   to_string(given)));
  return a;
}

// The i-th of n evenly spaced values from `from` to `to`, both included.
double step(double from, double to, size_t i, size_t n) {
  return n == 1 ? from : from + (to - from) * double(i) / double(n - 1);
}

}  // namespace

bool eye_path_key_applies(const std::string& key, const std::string& kind) {
  if (key.rfind(kEyePathPrefix, 0) != 0) return false;
  if (kind == "none") return false;
  const std::string name = key.substr(std::string(kEyePathPrefix).size());
  if (name == "kind") return true;
  const auto it = kind_keys().find(kind);
  return it != kind_keys().end() &&
         std::find(it->second.begin(), it->second.end(), name) != it->second.end();
}

namespace {

using LocatedValues = std::map<std::string, LocatedValue>;

const SourceLocation& eye_path_key_location(const LocatedValues& located, const std::string& name) {
  return located.at(kEyePathPrefix + name).where;
}

// Every [scene.eye_path] key given must be one the point's kind reads.
void check_keys_read_by_kind(const LocatedValues& located, const std::string& kind,
                             const std::set<std::string>& given) {
  for (const std::string& key : given) {
    if (key.rfind(kEyePathPrefix, 0) != 0 || key == std::string(kEyePathPrefix) + "kind") continue;
    if (eye_path_key_applies(key, kind)) continue;
    const std::string name = key.substr(std::string(kEyePathPrefix).size());
    throw Error(
        located.at(key).where,
        fmt::format("key '{}' of [scene.eye_path] is read by kind = {}, but this point's "
                    "kind is \"{}\" ({}); expected the key dropped or kind set",
                    name, kinds_reading(name), kind, eye_path_key_location(located, "kind").str()));
  }
}

// The eyes of the path, frame by frame, before any is checked.
std::vector<glm::dvec3> path_eyes(const LocatedValues& located, const PointSettings& settings,
                                  const std::set<std::string>& given) {
  const EyePathSettings& path = settings.eye_path;
  // A kind that cannot go without one of its keys names it at the kind's line.
  const auto require = [&](const char* kind_name, const std::string& key, const char* what) {
    if (!given.count(kEyePathPrefix + key))
      throw Error(
          eye_path_key_location(located, "kind"),
          fmt::format("[scene.eye_path] kind = \"{}\" needs key '{}', {}", kind_name, key, what));
  };
  const glm::dvec3 placed = settings.scene.eye;
  const glm::dvec3 centre = settings.scene.reflector_center;
  std::vector<glm::dvec3> eyes;
  const size_t n = size_t(path.frames);
  switch (path.kind) {
    case EyePathKind::kNone:
      eyes = {placed};
      break;
    case EyePathKind::kOrbit: {
      const glm::dvec3 axis =
          orbit_axis(path.axis, placed - centre, eye_path_key_location(located, "axis"));
      for (size_t i = 0; i < n; ++i)
        eyes.push_back(centre +
                       rotated(placed - centre, axis, step(path.from_deg, path.to_deg, i, n)));
      break;
    }
    case EyePathKind::kDolly:
      for (size_t i = 0; i < n; ++i)
        eyes.push_back(centre + step(path.from_scale, path.to_scale, i, n) * (placed - centre));
      break;
    case EyePathKind::kLine:
      require("line", "end", "the last eye (the first is scene.eye)");
      for (size_t i = 0; i < n; ++i)
        eyes.push_back(placed + step(0.0, 1.0, i, n) * (path.end - placed));
      break;
    case EyePathKind::kList:
      require("list", "positions", "the eyes as [[x, y, z], ...]");
      eyes = parse_eye_positions(path.positions, eye_path_key_location(located, "positions"));
      break;
  }
  return eyes;
}

// Frame `i` at `eye`, its angle and distance against the placed eye's; the error names `where`.
Frame frame_at(size_t i, const glm::dvec3& eye, const PointSettings& settings,
               const Reflector& reflector, const SourceLocation& where) {
  const glm::dvec3 placed = settings.scene.eye;
  const glm::dvec3 centre = settings.scene.reflector_center;
  const double placed_distance = glm::length(placed - centre);
  Frame f;
  f.eye = eye;
  const glm::dvec3 offset = f.eye - centre;
  const double length = glm::length(offset);
  // Coordinates near the double range square past it: the distance is then no number.
  if (!std::isfinite(length) || !std::isfinite(placed_distance))
    throw Error(where, fmt::format("frame {}'s eye {} is out of range: its distance from "
                                   "the reflector centre {} is not finite ({}); expected "
                                   "an eye within about 1e150 of it",
                                   i, to_string(f.eye), to_string(centre),
                                   std::isfinite(length) ? placed_distance : length));
  if (!(length > 0) || !(placed_distance > 0))
    throw Error(where, fmt::format("frame {}'s eye {} lies on the reflector centre; expected "
                                   "eyes outside the reflector",
                                   i, to_string(f.eye)));
  f.angle_deg = glm::degrees(std::acos(
      std::clamp(glm::dot(offset, placed - centre) / (length * placed_distance), -1.0, 1.0)));
  f.distance_ratio = length / placed_distance;
  try {
    specular_point(reflector, f.eye, glm::dvec3(0.0));  // the eye's look-at: it must exist
  } catch (const Error& e) {
    if (settings.eye_path.kind == EyePathKind::kNone) throw;
    throw Error(where, fmt::format("[scene.eye_path] frame {} puts the eye at {}, where it cannot "
                                   "look at the object in the reflector ({}); expected a path that "
                                   "stays outside the reflector and off the line behind it",
                                   i, to_string(f.eye), e.what()));
  }
  return f;
}

}  // namespace

std::vector<Frame> eye_path_frames(const LocatedValues& located, const PointSettings& settings,
                                   const std::set<std::string>& given) {
  const EyePathSettings& path = settings.eye_path;
  check_keys_read_by_kind(located, std::string(eye_path_kind_name(path.kind)), given);
  const std::vector<glm::dvec3> eyes = path_eyes(located, settings, given);
  const Reflector reflector =
      make_reflector(settings.scene.reflector, settings.scene.reflector_center,
                     settings.scene.reflector_radius, located.at("scene.reflector").where);
  const SourceLocation& where = path.kind == EyePathKind::kNone
                                    ? located.at("scene.eye").where
                                    : eye_path_key_location(located, "kind");
  std::vector<Frame> frames;
  for (size_t i = 0; i < eyes.size(); ++i)
    frames.push_back(frame_at(i, eyes[i], settings, reflector, where));
  return frames;
}

}  // namespace occam
