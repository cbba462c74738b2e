#include "experiment/plan.h"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "cameras/registry.h"
#include "experiment/capture_estimate.h"
#include "experiment/motion.h"
#include "experiment/point_rays.h"
#include "experiment/refraction_stage.h"
#include "experiment/schema.h"
#include "experiment/shape_keys.h"
#include "experiment/view_warnings.h"
#include "impostor/placement.h"
#include "intersect/method.h"
#include "reflect/reflector_setup.h"
#include "scene/object_source.h"
#include "scene/wobble.h"
#include "util/suggest.h"

namespace occam {
namespace {

// Keys that change no number: in a point's settings, but not in its canonical parameters, so
// neither its id nor its scene's depends on them (as experiment.name, which is in neither).
constexpr const char* kImportMemoryKey = "scene.import_memory";
const std::vector<std::string> kKeysOutsideTheId = {kImportMemoryKey};

// `params` as canonical JSON, only the keys starting with `prefix` and none with an `except`.
std::string canonical_of(const std::map<std::string, ParamValue>& params,
                         const std::string& prefix = "",
                         const std::vector<std::string>& except = {}) {
  std::string s = "{";
  for (const auto& [key, v] : params) {
    const std::string& k = key;  // clang 15 cannot capture a structured binding (P1091)
    if (!prefix.empty() && k.rfind(prefix, 0) != 0) continue;
    if (std::any_of(except.begin(), except.end(),
                    [&](const std::string& e) { return k.rfind(e, 0) == 0; }))
      continue;
    if (s.size() > 1) s += ",";
    s += "\"" + k + "\":" + value_json(v);
  }
  return s + "}";
}

std::map<std::string, ParamValue> values_of(const std::map<std::string, LocatedValue>& located) {
  std::map<std::string, ParamValue> values;
  for (const auto& [k, v] : located) values[k] = v.value;
  return values;
}

double memory_budget_mib() {
  const char* v = std::getenv("OCCAM_MEMORY_BUDGET_MIB");
  return v ? std::atof(v) : 1024.0;
}

// What would otherwise fail after the captures: a method the camera cannot run, and a camera
// (as placed, with the user's parameters) whose image holds no vertex of the object.
void check_method_and_view(const std::map<std::string, LocatedValue>& located,
                           const PointSettings& settings, const Camera<double>& camera,
                           const std::vector<glm::dvec3>& vertices) {
  const Method method = settings.intersect.method;
  if (method == Method::kEnvmap) return;  // its own cube map, not this camera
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

// A swept camera key varies only points of that camera (or whose face maps it captures); with
// none, the axis does nothing.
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

// The point's frames: its eye path's eyes and its motion's poses, frame by frame (either may
// have one frame, held for all), each with the frame its capture policy captures it at.
std::vector<Frame> point_frames(const std::map<std::string, LocatedValue>& located,
                                const PointSettings& settings, const std::set<std::string>& given) {
  std::vector<Frame> frames = eye_path_frames(located, settings, given);
  const std::vector<glm::dmat4> poses = motion_poses(located, settings.motion, given);
  if (frames.size() > 1 && poses.size() > 1 && frames.size() != poses.size())
    throw Error(located.at("scene.motion.frames").where,
                fmt::format("[scene.motion] has {} frames and [scene.eye_path] {}; expected as "
                            "many, frame by frame",
                            poses.size(), frames.size()));
  if (frames.size() == 1) frames.resize(poses.size(), frames[0]);
  const Wobble wobble = motion_wobble(settings.motion);
  const ImpostorSettings& impostor = settings.impostor;
  for (size_t f = 0; f < frames.size(); ++f) {
    frames[f].pose = poses[poses.size() == 1 ? 0 : f];
    frames[f].wobble = wobble;
    frames[f].wobble_frame = wobble.amplitude != 0.0 ? f : 0;
    frames[f].capture_frame =
        capture_frame_of(f, impostor.capture_policy, size_t(impostor.capture_every_k));
  }
  return frames;
}

// The point's impostor camera as a capture of the object bounded by `bounds` places it: at the
// reflector centre, fitted to the sphere, with the point's own camera keys.
std::unique_ptr<Camera<double>> placed_camera(const std::map<std::string, LocatedValue>& located,
                                              const PointSettings& settings,
                                              const BoundingSphere& bounds) {
  const std::string& camera = settings.impostor.camera;
  ParamSet given;
  for (const auto& [k, v] : located)
    if (k.rfind(camera + ".", 0) == 0) given.set(k.substr(camera.size() + 1), v.value, v.where);
  const ParamSet params = place_camera_at(camera, settings.scene.reflector_center, bounds,
                                          settings.impostor.resolution, given);
  return make_camera<double>(camera, params, located.at("impostor.camera").where);
}

std::string pose_json(const glm::dmat4& m) {
  std::string s = "[";
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) s += fmt::format("{}{:.17g}", c + r ? "," : "", m[c][r]);
  return s + "]";
}

// Each frame's stage keys: the object at its pose, the rays and truth of its eye there, its
// reference, and the capture (or cube map) of its capture frame's pose. Frames, and points, that
// share a key share the stage; without an eye path or motion the keys are the scene's.
void key_frames(Point& p, std::vector<Frame> frames, const std::string& camera, bool envmap) {
  const bool truth = p.settings.metrics.ground_truth;
  const bool analytic = p.settings.metrics.truth == Truth::kAnalytic;
  const std::string res = std::to_string(p.settings.impostor.resolution);
  const std::string reference_res = std::to_string(p.settings.metrics.reference_resolution);
  const std::string band_res =
      p.settings.metrics.band_unit == LengthUnit::kTexels ? "/band_texels_of/" + res : "";
  std::map<std::string, ParamValue> capture;  // what a capture depends on besides the scene
  for (const auto& [k, v] : p.params)
    if ((k.rfind("impostor.", 0) == 0 && k.rfind("impostor.capture_", 0) != 0) ||
        k.rfind(camera + ".", 0) == 0 || k == "metrics.capture_error")
      capture[k] = v;
  for (Frame& f : frames) {
    const std::string wobble =
        f.wobble_frame == 0 ? ""
                            : fmt::format("/wobble/{:.17g},{:.17g},{:.17g}/{}", f.wobble.amplitude,
                                          f.wobble.wavenumber, f.wobble.rate, f.wobble_frame);
    f.scene_key = f.pose == glm::dmat4(1.0) && wobble.empty()
                      ? p.scene_key
                      : hash_hex(p.scene_key + "/pose/" + pose_json(f.pose) + wobble);
    const std::string eye = p.has_eye_path() ? "/eye/" + value_json(f.eye) : "";
    const std::string truth_base = analytic ? hash_hex(f.scene_key + "/analytic") : f.scene_key;
    f.truth_key = !truth ? "" : eye.empty() ? truth_base : hash_hex(truth_base + eye);
    // The reference has its own resolution: the impostor's matters only to a band in its texels.
    if (truth)
      f.reference_key = hash_hex(f.truth_key + "/reference/" + reference_res + band_res + "/" +
                                 canonical_of(p.params, "metrics.band"));
  }
  for (Frame& f : frames) {
    const std::string& scene = frames[f.capture_frame].scene_key;
    if (envmap)
      f.envmap_key = hash_hex(scene + "/envmap/" + res);
    else
      f.capture_key = hash_hex(scene + canonical_of(capture));
  }
  p.capture_key = frames[0].capture_key;
  p.envmap_key = frames[0].envmap_key;
  p.frames = std::move(frames);
}

// The shape's keys as canonical JSON: objects loaded once per name and shape.
std::string shape_canonical(const ShapeParams& shape) {
  std::map<std::string, ParamValue> values;
  for (const auto& [k, v] : shape.values()) values["shape." + k] = v.value;
  return canonical_of(values);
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
  return number_of(at(key));
}

StageCounts count_stages(const std::vector<Point>& points) {
  std::set<std::string> scenes, truths, references, captures, envmaps;
  StageCounts c;
  for (const Point& p : points) {
    scenes.insert(p.scene_key);
    for (const Frame& f : p.frames) {
      scenes.insert(f.scene_key);  // a moved object is a scene of its own (a BVH rebuilt)
      if (!f.truth_key.empty() && truths.insert(f.truth_key).second)
        c.refractions += p.settings.scene.refracts();
      if (!f.reference_key.empty()) references.insert(f.reference_key);
      if (!f.capture_key.empty()) captures.insert(f.capture_key);
      if (!f.envmap_key.empty()) envmaps.insert(f.envmap_key);
    }
    c.intersections += p.frames.size();  // one per frame, on the capture its policy keeps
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
  std::set<std::string> seen;
  // Per scene and eye path, checked once for what its eyes see: the warnings of its points.
  std::map<std::string, std::vector<std::string>> view_warnings;
  // Each object once: its bounds for placement, a tracer for the plan's view checks.
  PlannedObjects own_objects;
  PlannedObjects& objects = options.objects ? *options.objects : own_objects;
  std::set<std::string> given;  // keys the descriptor or --set gave, as a value or an axis
  for (const auto& [k, v] : d.base) given.insert(k);
  for (const SweepAxis& a : d.axes) given.insert(a.keys.begin(), a.keys.end());
  const bool eye_given = given.count("scene.eye") > 0;
  // With [scene.motion] kind swept, a motion key one of the swept kinds reads is for the other
  // kinds' points to drop, not an error.
  std::set<std::string> motion_given = given;
  for (const SweepAxis& a : d.axes)
    for (size_t k = 0; k < a.keys.size(); ++k)
      if (a.keys[k] == std::string(kMotionPrefix) + "kind")
        for (const std::vector<LocatedValue>& row : a.values)
          std::erase_if(motion_given, [&](const std::string& key) {
            return motion_key_applies(key, std::get<std::string>(row[k].value));
          });
  for (auto& located : expanded) {
    PointSettings settings = read_point_settings(values_of(located));
    check_reflector(settings.scene.reflector, located.at("scene.reflector").where);
    if (!eye_given) {
      settings.scene.eye = settings.scene.refracts() ? default_refraction_eye()
                                                     : default_eye(settings.scene.reflector);
      located["scene.eye"] = {settings.scene.eye, located.at("scene.reflector").where};
    }
    std::vector<Frame> frames = point_frames(located, settings, motion_given);
    const std::string path_kind(eye_path_kind_name(settings.eye_path.kind));
    const std::string motion_kind(motion_kind_name(settings.motion.kind));
    const bool moving = settings.motion.kind != MotionKind::kNone;
    const CapturePolicy policy = settings.impostor.capture_policy;
    const std::string& camera = settings.impostor.camera;
    find_camera(camera, located.at("impostor.camera").where);
    const bool envmap = settings.intersect.method == Method::kEnvmap;
    const std::string& object = settings.scene.object;
    check_object(object, located.at("scene.object").where);
    const ShapeParams shape = shape_of(located, object);
    const std::string object_key = object + shape_canonical(shape);
    {
      // The camera's own checks (combinations, folds, a graph's planes) before any work, at the
      // keys' places, on the camera as the run will place it in the scene.
      if (!objects.count(object_key)) {
        Scene scene;  // bounded as the scene stage bounds it
        std::vector<std::string> warnings;
        scene.objects.push_back(
            {object, load_object(object, located.at("scene.object").where, &warnings, shape,
                                 settings.scene.import_memory)});
        const TriangleMesh& mesh = scene.objects[0].mesh;
        std::vector<glm::dvec3> sample, sample_normals;
        const std::vector<glm::dvec3> normals = vertex_normals(mesh);
        const size_t stride = std::max<size_t>(1, mesh.positions.size() / 4096);
        for (size_t i = 0; i < mesh.positions.size(); i += stride) {
          sample.emplace_back(mesh.positions[i]);
          sample_normals.push_back(normals[i]);
        }
        objects[object_key] = {scene.bounding_sphere(), std::make_unique<EmbreeTracer>(scene),
                               std::move(sample), std::move(sample_normals), std::move(warnings)};
      }
      const PlannedObject& planned = objects[object_key];
      check_method_and_view(located, settings, *placed_camera(located, settings, planned.bounds),
                            planned.vertices);
      if (policy == CapturePolicy::kOnError)
        plan_on_error(frames, settings.impostor.capture_on_error_texels, planned.bounds,
                      planned.vertices, planned.normals, [&](const BoundingSphere& bounds) {
                        return placed_camera(located, settings, bounds);
                      });
    }
    check_refraction_keys(located, settings.scene);
    const std::string face_camera =
        settings.scene.reads_face_maps() ? settings.scene.face_map_camera : "";
    // Camera keys apply only to points of that camera (or whose face maps it captures): a
    // pinhole point is not multiplied by SPOC axes.
    Point p;
    for (const auto& [k, v] : located) {
      const std::string section = k.substr(0, k.find('.'));
      const bool camera_key = !find_section(section);
      if (camera_key && section != camera && section != face_camera) continue;
      if (section == "shape" && !reads_shape_key(object, k)) continue;
      if (k == "experiment.name" || k == "experiment.description") continue;
      if (k.rfind(kEyePathPrefix, 0) == 0 && !eye_path_key_applies(k, path_kind)) continue;
      if (k.rfind(kMotionPrefix, 0) == 0 && !motion_key_applies(k, motion_kind)) continue;
      // A capture policy means something only over several frames, k only for every_k, the
      // threshold only for on_error.
      if ((k == "impostor.capture_policy" && frames.size() == 1) ||
          (k == "impostor.capture_every_k" &&
           (frames.size() == 1 || policy != CapturePolicy::kEveryK)) ||
          (k == "impostor.capture_on_error_texels" &&
           (frames.size() == 1 || policy != CapturePolicy::kOnError)))
        continue;
      if (!refraction_key_applies(k, settings.scene)) continue;
      if (envmap && (k == "impostor.capture" || camera_key))
        continue;  // envmap captures its own cube
      p.params[k] = v.value;
    }
    // The label of its camera: envmap's own six faces.
    if (envmap) p.params["impostor.camera"] = std::string("cube");
    p.settings = read_point_settings(p.params);
    const int64_t res = p.settings.impostor.resolution;
    const double mib = double(res) * double(res) * 64.0 / (1 << 20);
    if (mib > memory_budget_mib())
      throw Error(
          located.at("impostor.resolution").where,
          fmt::format(
              "key 'impostor.resolution' = {}: one impostor needs about {:.0f} MiB of image "
              "memory, over "
              "the {:.0f} MiB budget (OCCAM_MEMORY_BUDGET_MIB); expected a smaller resolution",
              res, mib, memory_budget_mib()));
    p.canonical = canonical_of(p.params, "", kKeysOutsideTheId);
    p.id = hash_hex(p.canonical);
    if (!seen.insert(p.id).second)
      continue;  // the same point reached through an axis that does not apply
    // The scene without its eye path and motion (their points share the scene's first capture),
    // with the sizes its object reads.
    p.scene_key = hash_hex(
        canonical_of(p.params, "scene.", {kEyePathPrefix, kMotionPrefix, kImportMemoryKey}) +
        canonical_of(p.params, "shape.") +
        (face_camera.empty() ? "" : canonical_of(p.params, face_camera + ".")));
    const bool truth = settings.metrics.ground_truth;
    const bool analytic = settings.metrics.truth == Truth::kAnalytic;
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
    if (truth && analytic && moving)
      throw Error(located.at("metrics.truth").where,
                  "key 'metrics.truth' = \"analytic\" traces the object where it was made; "
                  "[scene.motion] moves it, so expected truth = \"embree\" (traced on the moved "
                  "object)");
    key_frames(p, std::move(frames), camera, envmap);
    // What the eyes see is checked once per scene and eye path; each point of it is warned.
    const auto [seen_view, first_of_view] =
        view_warnings.try_emplace(p.scene_key + canonical_of(p.params, kEyePathPrefix));
    if (first_of_view) {
      warn_blind_frames(p, *objects.at(object_key).tracer, located, seen_view->second);
      warn_eyes_inside(p, *objects.at(object_key).tracer, located, seen_view->second);
    }
    p.warnings = objects.at(object_key).warnings;
    p.warnings.insert(p.warnings.end(), seen_view->second.begin(), seen_view->second.end());
    for (const std::string& w : p.warnings)
      if (std::find(plan.warnings.begin(), plan.warnings.end(), w) == plan.warnings.end())
        plan.warnings.push_back(w);
    plan.points.push_back(std::move(p));
  }
  check_camera_axes_apply(d, plan);
  check_shape_keys_apply(d, plan);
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
    std::set<std::string> captures;
    for (const Frame& f : p.frames) captures.insert(f.capture_key + f.envmap_key);
    const std::string frames =
        p.frames.size() < 2 ? ""
        : captures.size() == 1
            ? fmt::format(" ({} frames, one capture)", p.frames.size())
            : fmt::format(" ({} frames, {} captures)", p.frames.size(), captures.size());
    s += fmt::format("  {} {} {}{}{}\n", p.id, p.settings.impostor.camera,
                     method_name(p.settings.intersect.method), varying, frames);
  }
  return s;
}

}  // namespace occam
