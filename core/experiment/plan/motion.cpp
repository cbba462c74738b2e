#include "experiment/plan/motion.h"

#include <algorithm>

#include <fmt/format.h>

#include "scene/scene.h"

namespace occam {

namespace {

// The keys each kind reads besides kind and frames.
const std::map<std::string, std::vector<std::string>>& kind_keys() {
  static const std::map<std::string, std::vector<std::string>> keys = {
      {"none", {}},
      {"rigid", {"translate", "axis", "rotate_deg"}},
      {"wobble", {"amplitude", "wavenumber", "rate"}}};
  return keys;
}

std::string kinds_reading(const std::string& name) {
  std::string kinds;
  for (const auto& [kind, names] : kind_keys())
    if (kind != "none" && (name == "frames" || std::count(names.begin(), names.end(), name)))
      kinds += (kinds.empty() ? "\"" : " or \"") + kind + "\"";
  return "kind = " + kinds;
}

}  // namespace

bool motion_key_applies(const std::string& key, const std::string& kind) {
  if (key.rfind(kMotionPrefix, 0) != 0 || kind == "none") return false;
  const std::string name = key.substr(std::string(kMotionPrefix).size());
  if (name == "kind" || name == "frames") return true;
  const auto it = kind_keys().find(kind);
  return it != kind_keys().end() &&
         std::find(it->second.begin(), it->second.end(), name) != it->second.end();
}

std::vector<glm::dmat4> motion_poses(const std::map<std::string, LocatedValue>& located,
                                     const MotionSettings& motion,
                                     const std::set<std::string>& given) {
  const SourceLocation& kind_where = located.at(std::string(kMotionPrefix) + "kind").where;
  const std::string kind(motion_kind_name(motion.kind));
  for (const std::string& key : given)
    if (key.rfind(kMotionPrefix, 0) == 0 && key != std::string(kMotionPrefix) + "kind" &&
        !motion_key_applies(key, kind)) {
      const std::string name = key.substr(std::string(kMotionPrefix).size());
      throw Error(located.at(key).where,
                  fmt::format("key '{}' of [scene.motion] is read by {}, but this point's kind "
                              "is \"{}\" ({}); expected the key dropped or kind set",
                              name, kinds_reading(name), kind, kind_where.str()));
    }
  if (motion.kind == MotionKind::kNone) return {glm::dmat4(1.0)};
  const size_t n = size_t(motion.frames);
  if (motion.kind == MotionKind::kWobble) return std::vector<glm::dmat4>(n, glm::dmat4(1.0));
  const glm::dvec3 axis = motion.axis;
  const double degrees = motion.rotate_deg;
  if (degrees != 0.0 && !(glm::length(axis) > 1e-12))
    throw Error(located.at(std::string(kMotionPrefix) + "axis").where,
                "key 'axis' of [scene.motion] is zero; expected the direction the object turns "
                "about, for example [0, 1, 0]");
  const glm::dvec3 translate = motion.translate;
  std::vector<glm::dmat4> poses;
  for (size_t i = 0; i < n; ++i) {
    const double t = n == 1 ? 0.0 : double(i) / double(n - 1);
    // The object is centred on the origin: turning about its centre is turning about the origin.
    poses.push_back(make_transform(t * translate, degrees != 0.0 ? axis : glm::dvec3(0, 1, 0),
                                   t * degrees, 1.0));
  }
  return poses;
}

Wobble motion_wobble(const MotionSettings& motion) {
  if (motion.kind != MotionKind::kWobble) return {};
  return {motion.amplitude, motion.wavenumber, motion.rate};
}

size_t capture_frame_of(size_t f, CapturePolicy policy, size_t every_k) {
  if (policy == CapturePolicy::kEveryFrame) return f;
  if (policy == CapturePolicy::kEveryK) return every_k == 0 ? 0 : f - f % every_k;
  return 0;  // once
}

}  // namespace occam
