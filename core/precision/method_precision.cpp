#include "precision/method_precision.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include <fmt/format.h>

#include "cameras/registry.h"
#include "groundtruth/embree_tracer.h"
#include "groundtruth/ray_sets.h"
#include "impostor/impostor.h"
#include "intersect/cpu_intersect.h"
#include "precision/stiff_cases.h"
#include "scene/object_source.h"

namespace occam {
namespace {

Scene object_scene(const std::string& object) {
  Scene scene;
  scene.objects.push_back({object, load_object(object, SourceLocation{"precision table"})});
  return scene;
}

// Rays that meet the unit sphere at `angle` radians to its surface: from 3 radii out, aimed
// past the centre at impact parameter cos(angle).
std::vector<Ray> grazing_rays(double angle, size_t count, std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  std::vector<Ray> rays;
  while (rays.size() < count) {
    const glm::dvec3 a(n(rng), n(rng), n(rng)), b(n(rng), n(rng), n(rng));
    if (glm::length(a) < 1e-6 || glm::length(glm::cross(a, b)) < 1e-6) continue;
    const glm::dvec3 origin = 3.0 * glm::normalize(a);
    const glm::dvec3 side = glm::normalize(glm::cross(origin, b));
    const glm::dvec3 target = std::cos(angle) * side;
    rays.push_back({origin, glm::normalize(target - origin)});
  }
  return rays;
}

bool finite(const BasicRayOutcome<float>& o) {
  return std::isfinite(o.t) && std::isfinite(o.position.x) && std::isfinite(o.position.y) &&
         std::isfinite(o.position.z);
}

MethodPrecision compare(Method method, const ImpostorTarget& target, const Camera<double>& cam_d,
                        const std::vector<Ray>& rays, double texel) {
  MethodPrecision r;
  std::vector<double> errors;
  const IntersectParams params;
  for (const Ray& ray : rays) {
    ++r.rays;
    const auto f = intersect_cpu_in(method, target, target.camera, params, ray);
    const auto d = intersect_cpu_in(method, target, cam_d, params, ray);
    if (!finite(f)) ++r.non_finite;
    r.hits_float += f.hit();
    r.hits_double += d.hit();
    if (f.hit() != d.hit()) ++r.hit_disagreements;
    if (!f.hit() || !d.hit()) continue;
    const double error = glm::length(glm::dvec3(f.position) - d.position) / texel;
    errors.push_back(error);
    const auto at = cam_d.project(d.position);
    r.position.offer(error, at ? at->pixel : glm::dvec2(0), at ? at->depth : 0);
  }
  if (!errors.empty()) {
    const size_t k = std::min(errors.size() - 1, errors.size() * 99 / 100);
    std::nth_element(errors.begin(), errors.begin() + std::ptrdiff_t(k), errors.end());
    r.position_p99 = errors[k];
  }
  return r;
}

struct MethodCase {
  std::string axis, value, object;
  int resolution;
  std::vector<Ray> rays;
};

std::vector<MethodCase> method_cases(const MethodTableOptions& o, std::mt19937_64& rng) {
  std::vector<MethodCase> cases;
  const Scene occluder = object_scene("procedural:two_spheres");
  for (int resolution : o.resolutions)
    cases.push_back({"resolution", fmt::format("{}", resolution), "procedural:two_spheres",
                     resolution, aimed_rays(occluder, o.rays, uint32_t(rng()))});
  for (double angle : o.grazing_angles)
    cases.push_back({"grazing (rad)", fmt::format("{:g}", angle), "procedural:sphere",
                     o.grazing_resolution, grazing_rays(angle, o.rays, rng)});
  return cases;
}

}  // namespace

std::vector<MethodPrecisionRow> measure_method_precision_table(const MethodTableOptions& options) {
  std::mt19937_64 rng(options.seed);
  const std::vector<MethodCase> cases = method_cases(options, rng);
  std::vector<MethodPrecisionRow> rows;
  for (const MethodCase& c : cases) {
    const Scene scene = object_scene(c.object);
    const EmbreeTracer tracer(scene);
    const BoundingSphere bounds = scene.bounding_sphere();
    for (const CameraEntry& entry : camera_registry()) {
      for (const NamedParams& set : precision_parameter_sets(entry)) {
        ImpostorDescription description(std::string(entry.name), bounds,
                                        ImpostorPlacement::toward(kPrecisionFromDirection),
                                        c.resolution, CapturePath::kExact);
        description.camera_params = set.params;
        const Impostor impostor = capture_impostor(description, scene, {.tracer = &tracer});
        // The impostor's pixel at the object's centre, in world units.
        const double texel = 2.0 * ObjectView::kMargin * bounds.radius / c.resolution;
        for (Method m : kAllMethods) {
          if (answers_from_cube(m) || !method_supports(m, impostor.camera_f().caps())) continue;
          rows.push_back({std::string(entry.name), set.name, std::string(method_name(m)), c.axis,
                          c.value,
                          compare(m, impostor.target(), impostor.camera_d(), c.rays, texel)});
        }
      }
    }
  }
  return rows;
}

std::string method_precision_findings(const std::vector<MethodPrecisionRow>& rows) {
  struct Summary {
    double p99 = 0, max = 0;
    std::string max_at;
    size_t rays = 0, disagreements = 0, non_finite = 0, over = 0;
  };
  std::map<std::string, Summary> by_method;
  for (const MethodPrecisionRow& r : rows) {
    Summary& m = by_method[r.method];
    m.p99 = std::max(m.p99, r.result.position_p99);
    if (r.result.position.value > m.max) {
      m.max = r.result.position.value;
      m.max_at = fmt::format("{}/{}, {} {}", r.camera, r.parameter_set, r.axis, r.value);
    }
    m.rays += r.result.rays;
    m.disagreements += r.result.hit_disagreements;
    m.non_finite += r.result.non_finite;
    m.over += r.result.position_p99 > kMethodPositionBudgetTexels;
  }
  std::string s;
  for (const auto& [method, m] : by_method)
    s += fmt::format(
        "- **{}**: p99 at most {:.1e} texels ({} rows over the budget), worst {:.1e} texels "
        "({}); {} of {} rays hit in one precision only; {} non-finite.\n",
        method, m.p99, m.over, m.max, m.max_at, m.disagreements, m.rays, m.non_finite);
  return s;
}

std::string method_precision_markdown(const std::vector<MethodPrecisionRow>& rows) {
  std::string s =
      "| camera | set | method | axis | value | hits float / double | hit disagree | non-finite "
      "| position max, texels (where) | p99 |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const MethodPrecisionRow& r : rows) {
    const MethodPrecision& p = r.result;
    s += fmt::format(
        "| {} | {} | {} | {} | {} | {} / {} of {} | {} | {} | {:.1e} at ({:.1f}, {:.1f}) | "
        "{:.1e} |\n",
        r.camera, r.parameter_set, r.method, r.axis, r.value, p.hits_float, p.hits_double, p.rays,
        p.hit_disagreements, p.non_finite, p.position.value, p.position.pixel.x, p.position.pixel.y,
        p.position_p99);
  }
  return s;
}

std::string method_precision_csv(const std::vector<MethodPrecisionRow>& rows) {
  std::string s =
      "camera,set,method,axis,value,rays,hits_float,hits_double,hit_disagreements,non_finite,"
      "position_max_texels,position_p99_texels\n";
  for (const MethodPrecisionRow& r : rows) {
    const MethodPrecision& p = r.result;
    s += fmt::format("{},{},{},{},\"{}\",{},{},{},{},{},{:.6e},{:.6e}\n", r.camera, r.parameter_set,
                     r.method, r.axis, r.value, p.rays, p.hits_float, p.hits_double,
                     p.hit_disagreements, p.non_finite, p.position.value, p.position_p99);
  }
  return s;
}

}  // namespace occam
