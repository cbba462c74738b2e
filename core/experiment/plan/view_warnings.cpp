#include "experiment/plan/view_warnings.h"

#include <functional>

#include <fmt/format.h>

#include "experiment/plan/point_rays.h"
#include "util/suggest.h"

namespace occam {
namespace {

// Whether `eye` is inside the closed object: every ray of a spread from it meets the object and
// leaves it there, its first face turned as a face is where a ray from far outside exits, not
// where it enters. The turn of entering faces is taken from a ray from far away, so a mesh that
// winds either way is judged alike.
bool inside_object(const glm::dvec3& eye, const EmbreeTracer& object) {
  constexpr double kFar = 1e4;  // bounding radii: every object is about the unit sphere
  const auto facing = [&](const glm::dvec3& origin, const glm::dvec3& direction) {
    const Hit hit = object.trace(Ray{origin, direction});
    return hit.hit() ? glm::dot(glm::dvec3(hit.normal), direction) : 0.0;
  };
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z) {
        if (x == 0 && y == 0 && z == 0) continue;
        // Off the axes a little, so that no ray runs along an edge of a box's faces.
        const glm::dvec3 d = glm::normalize(glm::dvec3(x + 0.011, y + 0.007, z + 0.003));
        const double entering = facing(eye - kFar * d, d), first = facing(eye, d);
        if (entering == 0.0 || first == 0.0 || (entering > 0.0) == (first > 0.0)) return false;
      }
  return true;
}

// The eyes of the point's frames with the object where it was loaded (unmoved) for which
// `holds` is true, as messages name them ("[x,y,z]", or "frame 3 at [x,y,z]" on an eye path).
std::vector<std::string> eyes_where(const Point& p,
                                    const std::function<bool(const glm::dvec3&)>& holds) {
  std::vector<std::string> eyes;
  for (size_t f = 0; f < p.frames.size(); ++f)
    if (p.frames[f].pose == glm::dmat4(1.0) && holds(p.frames[f].eye))
      eyes.push_back(p.has_eye_path()
                         ? fmt::format("frame {} at {}", f, value_json(p.frames[f].eye))
                         : value_json(p.frames[f].eye));
  return eyes;
}

}  // namespace

void warn_blind_frames(const Point& p, const EmbreeTracer& object,
                       const std::map<std::string, LocatedValue>& located,
                       std::vector<std::string>& warnings) {
  const std::vector<std::string> blind = eyes_where(
      p, [&](const glm::dvec3& eye) { return share_of_rays_hitting(p, eye, object) == 0.0; });
  if (blind.empty()) return;
  warnings.push_back(fmt::format(
      "{}: the {} reflector at {} shows the eye at {} nothing of the object: none of its "
      "reflected rays meets the object, so points {} and the others of this scene get no "
      "ground-truth hits there (expected scene.eye{} or scene.reflector_center placed so the "
      "object appears in the reflector)",
      located.at("scene.reflector").where.str(), p.settings.scene.reflector,
      value_json(p.at("scene.reflector_center")), join(blind, ", "), p.id,
      p.has_eye_path() ? ", [scene.eye_path]" : ""));
}

void warn_eyes_inside(const Point& p, const EmbreeTracer& object,
                      const std::map<std::string, LocatedValue>& located,
                      std::vector<std::string>& warnings) {
  const std::vector<std::string> inside =
      eyes_where(p, [&](const glm::dvec3& eye) { return inside_object(eye, object); });
  if (inside.empty()) return;
  warnings.push_back(fmt::format(
      "{}: the eye at {} is inside the object (every ray from it meets the object's inside "
      "first), so points {} and the others of this scene measure no view of it (expected "
      "scene.eye{} outside the object)",
      located.at("scene.eye").where.str(), join(inside, ", "), p.id,
      p.has_eye_path() ? " and [scene.eye_path]" : ""));
}

}  // namespace occam
