#include "experiment/motion.h"

#include <fmt/format.h>

#include "scene/scene.h"

namespace occam {

std::vector<glm::dmat4> motion_poses(const std::map<std::string, LocatedValue>& located,
                                     const std::set<std::string>& given) {
  const auto value = [&](const std::string& name) -> const LocatedValue& {
    return located.at(kMotionPrefix + name);
  };
  const LocatedValue& kind = value("kind");
  if (std::get<std::string>(kind.value) == "none") {
    for (const std::string& key : given)
      if (key.rfind(kMotionPrefix, 0) == 0 && key != std::string(kMotionPrefix) + "kind")
        throw Error(located.at(key).where,
                    fmt::format("key '{}' of [scene.motion] is read by kind = \"rigid\", but this "
                                "point has no motion ({}); expected kind = \"rigid\" or the key "
                                "dropped",
                                key.substr(std::string(kMotionPrefix).size()), kind.where.str()));
    return {glm::dmat4(1.0)};
  }
  const glm::dvec3 axis = std::get<glm::dvec3>(value("axis").value);
  const double degrees = std::get<double>(value("rotate_deg").value);
  if (degrees != 0.0 && !(glm::length(axis) > 1e-12))
    throw Error(value("axis").where,
                "key 'axis' of [scene.motion] is zero; expected the direction the object turns "
                "about, for example [0, 1, 0]");
  const glm::dvec3 translate = std::get<glm::dvec3>(value("translate").value);
  const size_t n = size_t(std::get<int64_t>(value("frames").value));
  std::vector<glm::dmat4> poses;
  for (size_t i = 0; i < n; ++i) {
    const double t = n == 1 ? 0.0 : double(i) / double(n - 1);
    // The object is centred on the origin: turning about its centre is turning about the origin.
    poses.push_back(make_transform(t * translate, degrees != 0.0 ? axis : glm::dvec3(0, 1, 0),
                                   t * degrees, 1.0));
  }
  return poses;
}

size_t capture_frame_of(size_t f, const std::string& policy, size_t every_k) {
  if (policy == "every_frame") return f;
  if (policy == "every_k") return every_k == 0 ? 0 : f - f % every_k;
  return 0;  // once
}

}  // namespace occam
