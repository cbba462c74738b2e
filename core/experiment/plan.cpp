#include "experiment/plan.h"

#include <cstdlib>
#include <map>
#include <set>

#include <fmt/format.h>

#include "cameras/registry.h"
#include "experiment/schema.h"
#include "experiment/stages.h"
#include "intersect/method.h"
#include "reflect/reflector_setup.h"
#include "render/placement.h"
#include "scene/object_source.h"
#include "util/suggest.h"

namespace occam {
namespace {

// `params` as canonical JSON, only the keys starting with `prefix` and none with `except`.
std::string canonical_of(const std::map<std::string, ParamValue>& params,
                         const std::string& prefix = "", const std::string& except = "") {
  std::string s = "{";
  for (const auto& [k, v] : params) {
    if (!prefix.empty() && k.rfind(prefix, 0) != 0) continue;
    if (!except.empty() && k.rfind(except, 0) == 0) continue;
    if (s.size() > 1) s += ",";
    s += "\"" + k + "\":" + value_json(v);
  }
  return s + "}";
}

double memory_budget_mib() {
  const char* v = std::getenv("OCCAM_MEMORY_BUDGET_MIB");
  return v ? std::atof(v) : 1024.0;
}

// What would otherwise fail after the captures: a method the camera cannot run, and a camera
// (as placed, with the user's parameters) whose image holds no vertex of the object.
void check_method_and_view(const std::map<std::string, LocatedValue>& located,
                           const Camera<double>& camera, const std::vector<glm::dvec3>& vertices) {
  const LocatedValue& method_value = located.at("intersect.method");
  const Method method = parse_method(std::get<std::string>(method_value.value), method_value.where);
  if (method == Method::kEnvmap) return;  // its own cube map, not this camera
  std::string why;
  if (!method_supports(method, camera.caps(), &why))
    throw Error(method_value.where,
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

// The sweep's size before any point is built: a product of axes that runs to millions would
// exhaust memory in planning alone.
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

// A swept camera key varies only points of that camera; with none, the axis does nothing.
void check_camera_axes_apply(const Descriptor& d, const Plan& plan) {
  std::set<std::string> cameras;
  for (const Point& p : plan.points) cameras.insert(p.text("impostor.camera"));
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

// Each eye of the point whose reflector shows it nothing of the object gets a warning.
void warn_blind_frames(const Point& p, const EmbreeTracer& object,
                       const std::map<std::string, LocatedValue>& located,
                       std::vector<std::string>& warnings) {
  std::vector<std::string> blind;
  for (size_t f = 0; f < p.frames.size(); ++f)
    if (share_of_rays_hitting(p, p.frames[f].eye, object) == 0.0)
      blind.push_back(p.has_eye_path()
                          ? fmt::format("frame {} at {}", f, value_json(p.frames[f].eye))
                          : value_json(p.frames[f].eye));
  if (blind.empty()) return;
  warnings.push_back(fmt::format(
      "{}: the {} reflector at {} shows the eye at {} nothing of the object: none of its "
      "reflected rays meets the object, so points {} and the others of this scene get no "
      "ground-truth hits there (expected scene.eye{} or scene.reflector_center placed so the "
      "object appears in the reflector)",
      located.at("scene.reflector").where.str(), p.text("scene.reflector"),
      value_json(p.at("scene.reflector_center")), join(blind, ", "), p.id,
      p.has_eye_path() ? ", [scene.eye_path]" : ""));
}

}  // namespace

std::string hash_hex(const std::string& text) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

std::string value_json(const ParamValue& v) {
  return to_string(v);
}

const ParamValue& Point::at(const std::string& key) const {
  auto it = params.find(key);
  if (it == params.end()) throw Error(fmt::format("internal: point {} has no '{}'", id, key));
  return it->second;
}

double Point::number(const std::string& key) const {
  const ParamValue& v = at(key);
  if (const auto* i = std::get_if<int64_t>(&v)) return double(*i);
  return std::get<double>(v);
}

StageCounts count_stages(const std::vector<Point>& points) {
  std::set<std::string> scenes, truths, references, captures, envmaps;
  StageCounts c;
  for (const Point& p : points) {
    scenes.insert(p.scene_key);
    for (const EyeFrame& f : p.frames) {
      if (!f.truth_key.empty() && truths.insert(f.truth_key).second)
        c.refractions += p.text("scene.rays") == "refract";
      if (!f.reference_key.empty()) references.insert(f.reference_key);
    }
    if (!p.capture_key.empty()) captures.insert(p.capture_key);
    if (!p.envmap_key.empty()) envmaps.insert(p.envmap_key);
    c.intersections += p.frames.size();  // one per frame, all on the point's one capture
  }
  c.scenes = scenes.size();
  c.ground_truths = truths.size();
  c.references = references.size();
  c.captures = captures.size();
  c.envmap_captures = envmaps.size();
  return c;
}

Plan make_plan(const Descriptor& d, const PlanOptions& options) {
  // Start every point from the schema's defaults, then the descriptor's base values.
  std::map<std::string, LocatedValue> base;
  for (const SchemaSection& s : experiment_schema())
    for (const ParamSpec& p : s.table.specs())
      base[s.name + "." + p.name] = {p.default_value, {d.file}};
  for (const auto& [k, v] : d.base) base[k] = v;

  check_point_count(d, options.max_points);
  std::vector<std::map<std::string, LocatedValue>> expanded = {base};
  for (const SweepAxis& axis : d.axes) {
    std::vector<std::map<std::string, LocatedValue>> next;
    for (const auto& p : expanded)
      for (const auto& values : axis.values) {
        auto q = p;
        for (size_t k = 0; k < axis.keys.size(); ++k) q[axis.keys[k]] = values[k];
        next.push_back(std::move(q));
      }
    expanded = std::move(next);
  }

  Plan plan;
  std::set<std::string> seen, scenes;  // scenes: each checked once for what its eye sees
  // Each object once: its bounds for placement, a tracer for the plan's view checks.
  PlannedObjects own_objects;
  PlannedObjects& objects = options.objects ? *options.objects : own_objects;
  std::set<std::string> given;  // keys the descriptor or --set gave, as a value or an axis
  for (const auto& [k, v] : d.base) given.insert(k);
  for (const SweepAxis& a : d.axes) given.insert(a.keys.begin(), a.keys.end());
  const bool eye_given = given.count("scene.eye") > 0;
  for (auto& located : expanded) {
    if (!eye_given) {
      const LocatedValue& reflector = located.at("scene.reflector");
      located["scene.eye"] = {default_eye(std::get<std::string>(reflector.value)), reflector.where};
    }
    std::vector<EyeFrame> frames = eye_path_frames(located, given);
    const std::string path_kind = std::get<std::string>(located.at("scene.eye_path.kind").value);
    const std::string camera = std::get<std::string>(located.at("impostor.camera").value);
    find_camera(camera, located.at("impostor.camera").where);
    const std::string method = std::get<std::string>(located.at("intersect.method").value);
    check_object(std::get<std::string>(located.at("scene.object").value),
                 located.at("scene.object").where);
    {
      // The camera's own checks (combinations, folds, a graph's planes) before any work, at the
      // keys' places, on the camera as the run will place it in the scene.
      const std::string object = std::get<std::string>(located.at("scene.object").value);
      if (!objects.count(object)) {
        Scene scene;  // bounded as the scene stage bounds it
        scene.objects.push_back(
            {object, load_object(object, located.at("scene.object").where, &plan.warnings)});
        const TriangleMesh& mesh = scene.objects[0].mesh;
        std::vector<glm::dvec3> sample;
        const size_t stride = std::max<size_t>(1, mesh.positions.size() / 4096);
        for (size_t i = 0; i < mesh.positions.size(); i += stride)
          sample.emplace_back(mesh.positions[i]);
        objects[object] = {scene.bounding_sphere(), std::make_unique<EmbreeTracer>(scene),
                           std::move(sample)};
      }
      ParamSet camera_params = place_camera_at(
          camera, std::get<glm::dvec3>(located.at("scene.reflector_center").value),
          objects[object].bounds, int(std::get<int64_t>(located.at("impostor.resolution").value)));
      for (const auto& [k, v] : located)
        if (k.rfind(camera + ".", 0) == 0)
          camera_params.set(k.substr(camera.size() + 1), v.value, v.where);
      const auto placed =
          make_camera<double>(camera, camera_params, located.at("impostor.camera").where);
      check_method_and_view(located, *placed, objects[object].vertices);
    }
    // Camera keys apply only to points of that camera: a pinhole point is not multiplied by SPOC
    // axes.
    Point p;
    for (const auto& [k, v] : located) {
      const std::string section = k.substr(0, k.find('.'));
      const bool camera_key = !find_section(section);
      if (camera_key && section != camera) continue;
      if (k == "experiment.name" || k == "experiment.description") continue;
      if (k.rfind(kEyePathPrefix, 0) == 0 && !eye_path_key_applies(k, path_kind)) continue;
      if (method == "envmap" && (k == "impostor.capture" || camera_key))
        continue;  // envmap captures its own cube
      p.params[k] = v.value;
    }
    if (method == "envmap") p.params["impostor.camera"] = std::string("cube");  // its own six faces
    const int64_t res = std::get<int64_t>(p.params.at("impostor.resolution"));
    const double mib = double(res) * double(res) * 64.0 / (1 << 20);
    if (mib > memory_budget_mib())
      throw Error(
          located.at("impostor.resolution").where,
          fmt::format(
              "key 'impostor.resolution' = {}: one impostor needs about {:.0f} MiB of image "
              "memory, over "
              "the {:.0f} MiB budget (OCCAM_MEMORY_BUDGET_MIB); expected a smaller resolution",
              res, mib, memory_budget_mib()));
    p.canonical = canonical_of(p.params);
    p.id = hash_hex(p.canonical);
    if (!seen.insert(p.id).second)
      continue;  // the same point reached through an axis that does not apply
    // The scene without its eye path: a path's points share the capture of the scene's.
    p.scene_key = hash_hex(canonical_of(p.params, "scene.", kEyePathPrefix));
    const bool truth = std::get<bool>(p.params.at("metrics.ground_truth"));
    // Embree's truth of a scene is shared by every point of it; analytic truth is another.
    const bool analytic = p.text("metrics.truth") == "analytic";
    const std::string truth_key = !truth     ? ""
                                  : analytic ? hash_hex(p.scene_key + "/analytic")
                                             : p.scene_key;
    if (truth && analytic && !analytic_object(p.text("scene.object")))
      throw Error(located.at("metrics.truth").where,
                  fmt::format("key 'metrics.truth' = \"analytic\" needs a procedural object "
                              "with a closed form (procedural:<{}>), not {}; expected truth = "
                              "\"embree\"",
                              join(analytic_object_names(), "|"), quoted(p.text("scene.object"))));
    // One reference per scene, eye and impostor resolution, whatever the camera or method; a
    // path's frames are keyed by their eyes, so points on one path share them.
    for (EyeFrame& f : frames) {
      const std::string eye = p.has_eye_path() ? "/eye/" + value_json(f.eye) : "";
      f.truth_key = truth_key.empty() ? "" : eye.empty() ? truth_key : hash_hex(truth_key + eye);
      if (truth)
        f.reference_key = hash_hex(p.scene_key + eye + "/reference/" + std::to_string(res) + "/" +
                                   canonical_of(p.params, "metrics.band"));
    }
    p.frames = std::move(frames);
    if (method == "envmap") {
      p.envmap_key = hash_hex(p.scene_key + "/envmap/" + std::to_string(res));
    } else {
      std::map<std::string, ParamValue> capture;
      for (const auto& [k, v] : p.params)
        if (k.rfind("impostor.", 0) == 0 || k.rfind(camera + ".", 0) == 0 ||
            k == "metrics.capture_error")
          capture[k] = v;
      p.capture_key = hash_hex(p.scene_key + canonical_of(capture));
    }
    if (scenes.insert(p.scene_key + canonical_of(p.params, kEyePathPrefix)).second)
      warn_blind_frames(p, *objects.at(p.text("scene.object")).tracer, located, plan.warnings);
    plan.points.push_back(std::move(p));
  }
  check_camera_axes_apply(d, plan);
  plan.stages = count_stages(plan.points);
  return plan;
}

std::string describe(const Plan& plan, const Descriptor& d) {
  std::string s = fmt::format("experiment '{}': {} point(s) from {} sweep axis group(s)\n", d.name,
                              plan.points.size(), d.axes.size());
  const StageCounts& c = plan.stages;
  s += fmt::format(
      "stages: scene load {}, ground truth {}, refraction {}, reference {}, capture {}, envmap "
      "capture {}, intersection {}, metrics {}, outputs {}\n",
      c.scenes, c.ground_truths, c.refractions, c.references, c.captures, c.envmap_captures,
      c.intersections, plan.points.size(), plan.points.size());
  for (const Point& p : plan.points) {
    std::string varying;
    for (const SweepAxis& a : d.axes)
      for (const std::string& k : a.keys)
        if (p.params.count(k)) varying += fmt::format(" {}={}", k, value_json(p.params.at(k)));
    const std::string frames =
        p.has_eye_path() ? fmt::format(" ({} frames, one capture)", p.frames.size()) : "";
    s += fmt::format("  {} {} {}{}{}\n", p.id, p.text("impostor.camera"),
                     p.text("intersect.method"), varying, frames);
  }
  return s;
}

}  // namespace occam
