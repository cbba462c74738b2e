#pragma once
// The typed settings of an experiment point, section by section. Each member is one descriptor
// key ("<section>.<member>"), defined once in point_settings.cpp with its doc and range; its
// default is the initialiser here. The stages read these fields; the schema's tables for these
// sections are made from the same definitions (experiment/spec/schema.h).
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "impostor/impostor.h"
#include "intersect/cube_probe.h"
#include "intersect/intersect_params.h"
#include "intersect/method.h"
#include "params/field_table.h"
#include "reflect/secondary_rays.h"
#include "refract/refraction_rays.h"

namespace occam {

struct ExperimentSettings {
  std::string name;
  int64_t seed = 12111;
  std::string description;
};

struct SceneSettings {
  std::string object = "assimp:PLY/Wuson.ply";
  std::string reflector = "sphere";
  glm::dvec3 reflector_center{2.2, 0.0, 0.0};
  double reflector_radius = 0.8;
  glm::dvec3 eye{0.8, 1.5, 2.0};
  double eye_fov_y_deg = 12.0;
  int eye_resolution = 256;
  SecondaryKind rays = SecondaryKind::kReflect;
  double eta = 1.0 / 1.5;
  ExitMethod exit = ExitMethod::kSingle;
  int back_face_resolution = 256;
  std::string face_map_camera = "pinhole";
  CapturePath face_map_capture = CapturePath::kExact;
  int face_layer_pairs = 1;
  int max_bounces = 4;
  int import_memory = 0;  // MiB; 0: derived from the mesh file's size

  bool refracts() const { return rays == SecondaryKind::kRefract; }
  // The exits that search face maps of the glass (back_search, wyman05, tir_k).
  bool reads_face_maps() const {
    return refracts() && (exit == ExitMethod::kBackSearch || exit == ExitMethod::kWyman05 ||
                          exit == ExitMethod::kTirK);
  }
};

// How the eye moves over a point's frames ([scene.eye_path], experiment/plan/eye_path.h).
enum class EyePathKind { kNone, kOrbit, kDolly, kLine, kList };
std::string_view eye_path_kind_name(EyePathKind kind);

struct EyePathSettings {
  EyePathKind kind = EyePathKind::kNone;
  int frames = 16;
  double from_deg = 0.0, to_deg = 90.0;
  glm::dvec3 axis{0.0};
  double from_scale = 0.75, to_scale = 1.5;
  glm::dvec3 end{0.0};
  std::string positions;  // "[x, y, z], ..." (parse_eye_positions)
};

// How the object moves over a point's frames ([scene.motion], experiment/plan/motion.h).
enum class MotionKind { kNone, kRigid, kWobble };
std::string_view motion_kind_name(MotionKind kind);

struct MotionSettings {
  MotionKind kind = MotionKind::kNone;
  int frames = 16;
  glm::dvec3 translate{0.0};
  glm::dvec3 axis{0.0, 1.0, 0.0};
  double rotate_deg = 0.0;
  double amplitude = 0.05, wavenumber = 6.0, rate = 0.3;
};

// When a point with several frames captures again.
enum class CapturePolicy { kOnce, kEveryFrame, kEveryK, kOnError };
std::string_view capture_policy_name(CapturePolicy policy);

struct ImpostorSettings {
  std::string camera = "pinhole";  // a registered camera's name (cameras/registry.h)
  int resolution = 256;
  CapturePath capture = CapturePath::kRaster;
  CapturePolicy capture_policy = CapturePolicy::kOnce;
  int capture_every_k = 4;
  double capture_on_error_texels = 2.0;
};

enum class Device { kVulkan, kCpu };

struct IntersectSettings {
  Method method = Method::kCurve;
  Device device = Device::kVulkan;
  IntersectParams knobs;    // every key of kIntersectKnobs
  CubeProbeSettings probe;  // the keys parallax_cube and distance_impostor read
};

enum class Truth { kEmbree, kAnalytic };
// The unit of a [metrics] length: the object's bounding radius (one length per scene), or the
// texel footprint of a pinhole fitted at the point's impostor resolution.
enum class LengthUnit { kBoundingRadii, kTexels };
std::string_view length_unit_name(LengthUnit unit);

struct MetricsSettings {
  bool ground_truth = true;
  Truth truth = Truth::kEmbree;
  int reference_resolution = 512;
  double band_width = 0.02;
  LengthUnit band_unit = LengthUnit::kBoundingRadii;
  double band_depth_jump = 0.1;
  double hit_tolerance = 0.02;
  LengthUnit hit_tolerance_unit = LengthUnit::kBoundingRadii;
  bool capture_error = true;
};

struct OutputSettings {
  bool images = true;
};

struct PointSettings {
  ExperimentSettings experiment;
  SceneSettings scene;
  EyePathSettings eye_path;  // [scene.eye_path]
  MotionSettings motion;     // [scene.motion]
  ImpostorSettings impostor;
  IntersectSettings intersect;
  MetricsSettings metrics;
  OutputSettings outputs;
};

// Each section's keys (bare names) with their docs, ranges and members.
const FieldTable<ExperimentSettings>& experiment_fields();
const FieldTable<SceneSettings>& scene_fields();
const FieldTable<EyePathSettings>& eye_path_fields();
const FieldTable<MotionSettings>& motion_fields();
const FieldTable<ImpostorSettings>& impostor_fields();
const FieldTable<MetricsSettings>& metrics_fields();
const FieldTable<OutputSettings>& output_fields();
// [intersect]: the method, the device, every knob of intersect/intersect_params.h, then the
// cube-map methods' keys (intersect/cube_probe.h).
std::vector<ParamSpec> intersect_specs();
// Whether `key` is a cube-map method's key that `method` reads (false for one it does not, true
// for every other key): planning leaves the others out of a point, so that they are not in its id.
bool cube_probe_key_applies(const std::string& key, Method method);
// The cube-map methods' [intersect] keys `method` reads (bare names), in the schema's order.
std::vector<ParamSpec> cube_probe_specs_read_by(Method method);

// The settings of a point's checked values ("<section>.<key>"); a key planning left out of the
// point, because it does not apply there, keeps its default.
PointSettings read_point_settings(const std::map<std::string, ParamValue>& params);

}  // namespace occam
