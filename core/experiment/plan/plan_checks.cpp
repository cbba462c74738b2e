#include "experiment/plan/plan_checks.h"

#include <cstdlib>
#include <set>

#include <fmt/format.h>

#include "experiment/spec/schema.h"
#include "intersect/method.h"
#include "reflect/reflector_setup.h"
#include "scene/object_source.h"
#include "util/suggest.h"

namespace occam {
namespace {

double memory_budget_mib() {
  const char* v = std::getenv("OCCAM_MEMORY_BUDGET_MIB");
  return v ? std::atof(v) : 1024.0;
}

}  // namespace

void check_method_and_view(const std::map<std::string, LocatedValue>& located,
                           const PointSettings& settings, const Camera<double>& camera,
                           const std::vector<glm::dvec3>& vertices) {
  const Method method = settings.intersect.method;
  if (answers_from_cube(method)) return;  // its own cube map, not this camera
  std::string why;
  if (!method_supports(method, camera.caps(), &why))
    throw Error(located.at("intersect.method").where,
                fmt::format("key 'intersect.method' = \"{}\" cannot run on camera '{}': {}; "
                            "expected another method (see occam cameras describe {})",
                            method_name(method), camera.name(), why, camera.name()));
  for (const glm::dvec3& v : vertices)
    if (const auto p = camera.project(v); p && p->pixel.x >= 0 && p->pixel.y >= 0 &&
                                          p->pixel.x < camera.width() &&
                                          p->pixel.y < camera.height())
      return;
  std::string given;
  const std::string prefix = std::string(camera.name()) + ".";
  for (const auto& [k, v] : located)
    if (k.rfind(prefix, 0) == 0)
      given += fmt::format(" {}={} ({})", k, value_json(v.value), v.where.str());
  throw Error(located.at("impostor.camera").where,
              fmt::format("camera '{}' as placed shows none of the object's vertices in its image "
                          "(its domain or view leaves the object out); expected parameters that "
                          "keep the object in view{}{}",
                          camera.name(), given.empty() ? "" : "; the point sets:", given));
}

void check_point_count(const Descriptor& d, size_t max_points) {
  double count = 1;
  std::string axes;
  for (const SweepAxis& a : d.axes) {
    count *= double(a.values.size());
    axes += fmt::format("{}{} ({} values)", axes.empty() ? "" : " x ", join(a.keys, " + "),
                        a.values.size());
  }
  if (count > double(max_points))
    throw Error(d.axes.empty() ? SourceLocation{d.file} : d.axes.front().where,
                fmt::format("the sweep makes {:.0f} points, over the limit of {}: {}; expected "
                            "fewer values per axis, or several experiments",
                            count, max_points, axes));
}

void check_camera_axes_apply(const Descriptor& d, const Plan& plan) {
  std::set<std::string> cameras;
  for (const Point& p : plan.points) {
    cameras.insert(p.settings.impostor.camera);
    if (p.settings.scene.reads_face_maps()) cameras.insert(p.settings.scene.face_map_camera);
  }
  for (const SweepAxis& a : d.axes)
    for (const std::string& k : a.keys) {
      const std::string section = k.substr(0, k.find('.'));
      if (find_section(section) || cameras.count(section)) continue;
      throw Error(a.where,
                  fmt::format("sweep key '{}' varies camera '{}', but no point uses that camera "
                              "(the points' cameras: {}); add '{}' to impostor.camera, or drop "
                              "the axis",
                              k, section, join({cameras.begin(), cameras.end()}, ", "), section));
    }
}

void check_image_memory(const std::map<std::string, LocatedValue>& located, int64_t res) {
  const double mib = double(res) * double(res) * 64.0 / (1 << 20);
  if (mib > memory_budget_mib())
    throw Error(
        located.at("impostor.resolution").where,
        fmt::format(
            "key 'impostor.resolution' = {}: one impostor needs about {:.0f} MiB of image "
            "memory, over "
            "the {:.0f} MiB budget (OCCAM_MEMORY_BUDGET_MIB); expected a smaller resolution",
            res, mib, memory_budget_mib()));
}

void check_truth(const std::map<std::string, LocatedValue>& located, const PointSettings& settings,
                 const ShapeParams& shape) {
  const bool truth = settings.metrics.ground_truth;
  const bool analytic = settings.metrics.truth == Truth::kAnalytic;
  const std::string& object = settings.scene.object;
  // Refracted rays through a built-in glass trace its closed form, whatever the object.
  const SceneSettings& scene = settings.scene;
  const bool smooth_glass =
      scene.refracts() &&
      smooth_reflector(scene.reflector, scene.reflector_center, scene.reflector_radius);
  if (truth && analytic && !analytic_object(object, shape) && !smooth_glass)
    throw Error(located.at("metrics.truth").where,
                fmt::format("key 'metrics.truth' = \"analytic\" needs a procedural object "
                            "with a closed form (procedural:<{}>), not {}, or rays refracted "
                            "through a glass sphere or torus; expected truth = \"embree\"",
                            join(analytic_object_names(), "|"), quoted(object)));
  if (truth && analytic && settings.motion.kind != MotionKind::kNone)
    throw Error(located.at("metrics.truth").where,
                "key 'metrics.truth' = \"analytic\" traces the object where it was made; "
                "[scene.motion] moves it, so expected truth = \"embree\" (traced on the moved "
                "object)");
}

}  // namespace occam
