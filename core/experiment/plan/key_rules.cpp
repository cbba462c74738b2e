#include "experiment/plan/key_rules.h"

#include <algorithm>

#include "experiment/plan/canonical.h"
#include "experiment/plan/eye_path.h"
#include "experiment/plan/motion.h"
#include "experiment/plan/plan.h"
#include "experiment/plan/shape_keys.h"
#include "experiment/spec/schema.h"
#include "intersect/method.h"

namespace occam {

namespace {

using Rule = bool (*)(const KeyContext&, const std::string&);

std::string section_name(const std::string& key) {
  return key.substr(0, key.find('.'));
}

// envmap captures its own cube, ssr reads the eye's buffer.
bool answered_by_impostor(const KeyContext& c, const std::string&) {
  return answers_from_impostor(c.settings.intersect.method);
}
bool answered_by_cube(const KeyContext& c, const std::string&) {
  return answers_from_cube(c.settings.intersect.method);
}
bool read_by_cube_method(const KeyContext& c, const std::string& key) {
  return cube_probe_key_applies(key, c.settings.intersect.method);
}
// A probe off the reflector's centre is another cube map; at the centre, envmap's.
bool probe_off_centre(const KeyContext& c, const std::string& key) {
  return read_by_cube_method(c, key) && c.settings.intersect.probe.probe_offset != glm::dvec3(0.0);
}
// ssr's buffer is rendered at every frame, whatever the capture policy.
bool captured_by_policy(const KeyContext& c) {
  return c.frames > 1 && c.settings.intersect.method != Method::kSsr;
}
bool of_impostor_camera(const KeyContext& c, const std::string& key) {
  return answered_by_impostor(c, key) && section_name(key) == c.settings.impostor.camera;
}
// The face maps' camera's keys belong to the refraction that captures through it.
bool of_face_map_camera(const KeyContext& c, const std::string& key) {
  return c.settings.scene.reads_face_maps() &&
         section_name(key) == c.settings.scene.face_map_camera;
}
bool read_by_object(const KeyContext& c, const std::string& key) {
  return reads_shape_key(c.settings.scene.object, key);
}
bool of_eye_path_kind(const KeyContext& c, const std::string& key) {
  return eye_path_key_applies(key, std::string(eye_path_kind_name(c.settings.eye_path.kind)));
}
bool of_motion_kind(const KeyContext& c, const std::string& key) {
  return motion_key_applies(key, std::string(motion_kind_name(c.settings.motion.kind)));
}
// A capture policy means something only over several frames, k only for every_k, the threshold
// only for on_error.
bool several_frames(const KeyContext& c, const std::string&) {
  return captured_by_policy(c);
}
bool every_k_policy(const KeyContext& c, const std::string&) {
  return captured_by_policy(c) && c.settings.impostor.capture_policy == CapturePolicy::kEveryK;
}
bool on_error_policy(const KeyContext& c, const std::string&) {
  return captured_by_policy(c) && c.settings.impostor.capture_policy == CapturePolicy::kOnError;
}
bool refracts(const KeyContext& c, const std::string&) {
  return c.settings.scene.refracts();
}
bool reads_face_maps(const KeyContext& c, const std::string&) {
  return c.settings.scene.reads_face_maps();
}
bool marches_layers(const KeyContext& c, const std::string&) {
  return c.settings.scene.refracts() && c.settings.scene.exit == ExitMethod::kTirK;
}
// The impostor's resolution sizes a band given in its texels.
bool band_in_texels(const KeyContext& c, const std::string&) {
  return c.settings.metrics.band_unit == LengthUnit::kTexels;
}
// And the hit tolerance given in its texels.
bool tolerance_in_texels(const KeyContext& c, const std::string&) {
  return c.settings.metrics.hit_tolerance_unit == LengthUnit::kTexels;
}

}  // namespace

const std::vector<KeyRule>& key_rules() {
  using enum StageId;
  static const std::vector<KeyRule> rules = {
      {"experiment.name", {}},
      {"experiment.description", {}},
      {"experiment", {{kIntersection}}},
      {"scene", {{kScene}}},
      {"scene.import_memory", {{kScene}}, false},
      {"scene.exit", {{kRefraction, refracts}}},
      {"scene.max_bounces", {{kRefraction, refracts}}},
      {"scene.back_face_resolution", {{kRefraction, reads_face_maps}}},
      {"scene.face_map_camera", {{kRefraction, reads_face_maps}}},
      {"scene.face_map_capture", {{kRefraction, reads_face_maps}}},
      {"scene.face_layer_pairs", {{kRefraction, marches_layers}}},
      {"scene.eye_path", {{kGroundTruth, of_eye_path_kind, true}}},
      {"scene.motion", {{kScene, of_motion_kind, true}}},
      {"shape", {{kScene, read_by_object}}},
      {"impostor", {{kCapture}}},
      {"impostor.resolution",
       {{kCapture, answered_by_impostor},
        {kEnvmapCapture, answered_by_cube},
        {kReference, band_in_texels},
        {kIntersection, tolerance_in_texels}}},
      {"impostor.capture", {{kCapture, answered_by_impostor}}},
      {"impostor.capture_policy", {{kCapture, several_frames, true}}},
      {"impostor.capture_every_k", {{kCapture, every_k_policy, true}}},
      {"impostor.capture_on_error_texels", {{kCapture, on_error_policy, true}}},
      {"intersect", {{kIntersection}}},
      {"intersect.probe_offset",
       {{kEnvmapCapture, probe_off_centre}, {kIntersection, read_by_cube_method}}},
      {"intersect.proxy", {{kIntersection, read_by_cube_method}}},
      {"intersect.proxy_scale", {{kIntersection, read_by_cube_method}}},
      {"intersect.iterations", {{kIntersection, read_by_cube_method}}},
      {"metrics", {{kIntersection}}},
      {"metrics.ground_truth", {{kGroundTruth}}},
      // A closed-form glass (truth = "analytic") is the refraction's too, traced or not.
      {"metrics.truth", {{kGroundTruth}, {kRefraction, refracts}}},
      {"metrics.reference_resolution", {{kReference}}},
      {"metrics.band_width", {{kReference}}},
      {"metrics.band_unit", {{kReference}}},
      {"metrics.band_depth_jump", {{kReference}}},
      {"metrics.capture_error", {{kCapture}}},
      {"outputs", {{kIntersection}}},
      {kCameraKeys, {{kCapture, of_impostor_camera}, {kRefraction, of_face_map_camera}}},
  };
  return rules;
}

const KeyRule& key_rule(const std::string& key) {
  const auto row = [](std::string_view name) -> const KeyRule* {
    const std::vector<KeyRule>& rules = key_rules();
    const auto it =
        std::find_if(rules.begin(), rules.end(), [&](const KeyRule& r) { return r.key == name; });
    return it == rules.end() ? nullptr : &*it;
  };
  if (const KeyRule* own = row(key)) return *own;
  if (const SchemaSection* section = section_of_key(key))
    if (const KeyRule* of_section = row(section->name)) return *of_section;
  return *row(kCameraKeys);
}

bool key_applies(const std::string& key, const KeyContext& c) {
  const std::vector<KeyUse>& uses = key_rule(key).uses;
  return std::any_of(uses.begin(), uses.end(),
                     [&](const KeyUse& u) { return !u.when || u.when(c, key); });
}

bool stage_reads(StageId stage, const std::string& key, const KeyContext& c) {
  const KeyRule& rule = key_rule(key);
  if (!rule.changes_numbers) return false;
  return std::any_of(rule.uses.begin(), rule.uses.end(), [&](const KeyUse& u) {
    return u.stage == stage && !u.through_frames && (!u.when || u.when(c, key));
  });
}

bool is_scene_key(std::string_view key) {
  if (!key.starts_with("scene.") && !key.starts_with("shape.")) return false;
  const KeyRule& rule = key_rule(std::string(key));
  return rule.changes_numbers &&
         std::any_of(rule.uses.begin(), rule.uses.end(),
                     [](const KeyUse& u) { return u.stage != StageId::kRefraction; });
}

std::vector<std::string> not_scene_keys() {
  std::vector<std::string> keys;
  for (const std::string& name : find_section("scene")->table.names())
    if (!is_scene_key("scene." + name)) keys.push_back("scene." + name);
  return keys;
}

std::string id_parameters(const Point& p) {
  std::map<std::string, ParamValue> numbers;
  for (const auto& [k, v] : p.params)
    if (key_rule(k).changes_numbers) numbers[k] = v;
  return canonical_of(numbers);
}

std::string stage_parameters(const Point& p, StageId stage, size_t frames) {
  const KeyContext c{p.settings, frames};
  std::map<std::string, ParamValue> read;
  for (const auto& [k, v] : p.params)
    if (stage_reads(stage, k, c)) read[k] = v;
  return canonical_of(read);
}

}  // namespace occam
