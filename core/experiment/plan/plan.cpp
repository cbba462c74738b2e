#include "experiment/plan/plan.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "cameras/registry.h"
#include "experiment/plan/canonical.h"
#include "experiment/plan/capture_estimate.h"
#include "experiment/plan/key_rules.h"
#include "experiment/plan/motion.h"
#include "experiment/plan/plan_checks.h"
#include "experiment/plan/point_rays.h"
#include "experiment/plan/refraction_keys.h"
#include "experiment/plan/shape_keys.h"
#include "experiment/plan/view_warnings.h"
#include "experiment/spec/schema.h"
#include "impostor/placement.h"
#include "intersect/method.h"
#include "reflect/reflector_setup.h"
#include "scene/object_source.h"
#include "scene/wobble.h"
#include "util/suggest.h"

namespace occam {
namespace {

std::map<std::string, ParamValue> values_of(const std::map<std::string, LocatedValue>& located) {
  std::map<std::string, ParamValue> values;
  for (const auto& [k, v] : located) values[k] = v.value;
  return values;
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

// Each frame's stage keys, stage by stage in the table's order (a key may read its upstream
// stages' keys of any frame): frames, and points, that share a key share the stage.
void key_frames(Point& p, std::vector<Frame> frames) {
  for (const StageDef& stage : stage_table())
    if (stage.make_key)
      for (size_t f = 0; f < frames.size(); ++f)
        frames[f].key(stage.id) = stage.make_key(p, frames, f);
  p.capture_key = frames[0].key(StageId::kCapture);
  p.envmap_key = frames[0].key(StageId::kEnvmapCapture);
  p.frames = std::move(frames);
}

// The shape's keys as canonical JSON: objects loaded once per name and shape.
std::string shape_canonical(const ShapeParams& shape) {
  std::map<std::string, ParamValue> values;
  for (const auto& [k, v] : shape.values()) values["shape." + k] = v.value;
  return canonical_of(values);
}

// Every point's values before any key is dropped: the schema's defaults, then the descriptor's
// base values, crossed with each sweep axis in turn.
std::vector<std::map<std::string, LocatedValue>> expand_sweep(const Descriptor& d,
                                                              size_t max_points) {
  std::map<std::string, LocatedValue> base;
  for (const SchemaSection& s : experiment_schema())
    for (const ParamSpec& p : s.table.specs())
      base[s.name + "." + p.name] = {p.default_value, {d.file}};
  for (const auto& [k, v] : d.base) base[k] = v;

  check_point_count(d, max_points);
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
  return expanded;
}

// Keys the descriptor or --set gave, as a value or an axis.
std::set<std::string> given_keys(const Descriptor& d) {
  std::set<std::string> given;
  for (const auto& [k, v] : d.base) given.insert(k);
  for (const SweepAxis& a : d.axes) given.insert(a.keys.begin(), a.keys.end());
  return given;
}

// With [scene.motion] kind swept, a motion key one of the swept kinds reads is for the other
// kinds' points to drop, not an error.
std::set<std::string> motion_given_keys(const Descriptor& d, std::set<std::string> given) {
  for (const SweepAxis& a : d.axes)
    for (size_t k = 0; k < a.keys.size(); ++k)
      if (a.keys[k] == std::string(kMotionPrefix) + "kind")
        for (const std::vector<LocatedValue>& row : a.values)
          std::erase_if(given, [&](const std::string& key) {
            return motion_key_applies(key, std::get<std::string>(row[k].value));
          });
  return given;
}

// What planning carries from point to point.
struct PlanState {
  PlannedObjects& objects;
  bool eye_given = false;
  std::set<std::string> motion_given;
  std::set<std::string> seen;  // the ids of the points planned
  // Per scene and eye path, checked once for what its eyes see: the warnings of its points.
  std::map<std::string, std::vector<std::string>> view_warnings;
  Plan plan;
};

// The point's settings as its values read them, with the eye its reflector (or glass) calls for
// where none was given.
PointSettings settings_of(std::map<std::string, LocatedValue>& located, bool eye_given) {
  PointSettings settings = read_point_settings(values_of(located));
  check_reflector(settings.scene.reflector, located.at("scene.reflector").where);
  if (!eye_given) {
    settings.scene.eye = settings.scene.refracts() ? default_refraction_eye()
                                                   : default_eye(settings.scene.reflector);
    located["scene.eye"] = {settings.scene.eye, located.at("scene.reflector").where};
  }
  return settings;
}

// The point's object, loaded on first use: bounded as the scene stage bounds it, with a tracer
// and a sample of its vertices (and their normals) for the view checks.
const PlannedObject& planned_object(PlannedObjects& objects, const std::string& key,
                                    const std::map<std::string, LocatedValue>& located,
                                    const PointSettings& settings, const ShapeParams& shape) {
  if (objects.count(key)) return objects[key];
  const std::string& object = settings.scene.object;
  Scene scene;
  std::vector<std::string> warnings;
  scene.objects.push_back({object, load_object(object, located.at("scene.object").where, &warnings,
                                               shape, settings.scene.import_memory)});
  const TriangleMesh& mesh = scene.objects[0].mesh;
  std::vector<glm::dvec3> sample, sample_normals;
  const std::vector<glm::dvec3> normals = vertex_normals(mesh);
  const size_t stride = std::max<size_t>(1, mesh.positions.size() / 4096);
  for (size_t i = 0; i < mesh.positions.size(); i += stride) {
    sample.emplace_back(mesh.positions[i]);
    sample_normals.push_back(normals[i]);
  }
  objects[key] = {scene.bounding_sphere(), std::make_unique<EmbreeTracer>(scene), std::move(sample),
                  std::move(sample_normals), std::move(warnings)};
  return objects[key];
}

// The camera's own checks (combinations, folds, a graph's planes) before any work, at the keys'
// places, on the camera as the run will place it in the scene; with capture on error, the
// frames it captures again at.
void check_camera_and_plan_captures(const std::map<std::string, LocatedValue>& located,
                                    const PointSettings& settings, const PlannedObject& planned,
                                    std::vector<Frame>& frames) {
  check_method_and_view(located, settings, *placed_camera(located, settings, planned.bounds),
                        planned.vertices);
  if (settings.impostor.capture_policy == CapturePolicy::kOnError)
    plan_on_error(frames, settings.impostor.capture_on_error_texels, planned.bounds,
                  planned.vertices, planned.normals, [&](const BoundingSphere& bounds) {
                    return placed_camera(located, settings, bounds);
                  });
}

// The keys some stage of the point reads (experiment/plan/key_rules.h): its parameters, and so
// its id. A pinhole point is not multiplied by SPOC axes.
std::map<std::string, ParamValue> point_params(const std::map<std::string, LocatedValue>& located,
                                               const KeyContext& keys) {
  std::map<std::string, ParamValue> params;
  for (const auto& [k, v] : located)
    if (key_applies(k, keys)) params[k] = v.value;
  // The label of its camera: the cube map's own six faces, ssr's eye.
  if (answers_from_cube(keys.settings.intersect.method))
    params["impostor.camera"] = std::string("cube");
  if (keys.settings.intersect.method == Method::kSsr)
    params["impostor.camera"] = std::string("eye");
  return params;
}

// What the eyes see is checked once per scene and eye path; each point of it is warned, and the
// plan lists each warning once.
void add_warnings(Point& p, const PlannedObject& object,
                  const std::map<std::string, LocatedValue>& located, PlanState& state) {
  const auto [seen_view, first_of_view] =
      state.view_warnings.try_emplace(p.scene_key + canonical_of(p.params, kEyePathPrefix));
  if (first_of_view) {
    warn_blind_frames(p, *object.tracer, located, seen_view->second);
    warn_eyes_inside(p, *object.tracer, located, seen_view->second);
  }
  p.warnings = object.warnings;
  p.warnings.insert(p.warnings.end(), seen_view->second.begin(), seen_view->second.end());
  std::vector<std::string>& listed = state.plan.warnings;
  for (const std::string& w : p.warnings)
    if (std::find(listed.begin(), listed.end(), w) == listed.end()) listed.push_back(w);
}

// One point of the sweep, checked and keyed, added to the plan unless an equal one is there.
void plan_point(std::map<std::string, LocatedValue>& located, PlanState& state) {
  const PointSettings settings = settings_of(located, state.eye_given);
  std::vector<Frame> frames = point_frames(located, settings, state.motion_given);
  const std::string& camera = settings.impostor.camera;
  find_camera(camera, located.at("impostor.camera").where);
  const std::string& object = settings.scene.object;
  check_object(object, located.at("scene.object").where);
  const ShapeParams shape = shape_of(located, object);
  const PlannedObject& planned =
      planned_object(state.objects, object + shape_canonical(shape), located, settings, shape);
  check_camera_and_plan_captures(located, settings, planned, frames);
  check_refraction_keys(located, settings.scene);
  Point p;
  p.params = point_params(located, KeyContext{settings, frames.size()});
  p.settings = read_point_settings(p.params);
  check_image_memory(located, p.settings.impostor.resolution);
  p.canonical = id_parameters(p);
  p.id = hash_hex(p.canonical);
  if (!state.seen.insert(p.id).second)
    return;  // the same point reached through an axis that does not apply
  // The scene without its eye path and motion (their points share the scene's first capture).
  for (const StageDef& stage : stage_table())
    p.stage_parameters[size_t(stage.id)] = stage_parameters(p, stage.id, frames.size());
  p.scene_key = hash_hex(p.parameters_of(StageId::kScene));
  check_truth(located, settings, shape);
  key_frames(p, std::move(frames));
  add_warnings(p, planned, located, state);
  state.plan.points.push_back(std::move(p));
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
  std::array<std::set<std::string>, kStageCount> keys;
  StageCounts c;
  for (const Point& p : points)
    for (const Frame& f : p.frames)
      for (const StageDef& stage : stage_table()) {
        if (!stage.make_key) {
          ++c[stage.id];  // once a frame, on the capture its policy keeps
          continue;
        }
        const std::string& key = stage_key(stage, p.settings, f);
        if (!key.empty() && keys[size_t(stage.id)].insert(key).second) ++c[stage.id];
      }
  return c;
}

Plan make_plan(const Descriptor& d, const PlanOptions& options) {
  std::vector<std::map<std::string, LocatedValue>> expanded = expand_sweep(d, options.max_points);
  // Each object once: its bounds for placement, a tracer for the plan's view checks.
  PlannedObjects own_objects;
  const std::set<std::string> given = given_keys(d);
  PlanState state{.objects = options.objects ? *options.objects : own_objects,
                  .eye_given = given.count("scene.eye") > 0,
                  .motion_given = motion_given_keys(d, given)};
  for (auto& located : expanded) plan_point(located, state);
  check_camera_axes_apply(d, state.plan);
  check_shape_keys_apply(d, state.plan);
  state.plan.stages = count_stages(state.plan.points);
  return std::move(state.plan);
}

std::string describe(const Plan& plan, const Descriptor& d) {
  std::string s = fmt::format("experiment '{}': {} point(s) from {} sweep axis group(s)\n", d.name,
                              plan.points.size(), d.axes.size());
  s += "stages:";
  for (const StageDef& stage : stage_table())
    s += fmt::format(" {} {},", stage.name, plan.stages[stage.id]);
  s += fmt::format(" metrics {}, outputs {}\n", plan.points.size(), plan.points.size());
  for (const Point& p : plan.points) {
    std::string varying;
    for (const SweepAxis& a : d.axes)
      for (const std::string& k : a.keys)
        if (p.params.count(k)) varying += fmt::format(" {}={}", k, value_json(p.params.at(k)));
    std::set<std::string> captures;
    for (const Frame& f : p.frames)
      captures.insert(f.key(StageId::kCapture) + f.key(StageId::kEnvmapCapture));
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
