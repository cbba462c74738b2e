// A point's typed settings: every key of the typed sections reaches its field, the schema's
// tables are made from the same definitions, and a key planning leaves out keeps its default.
#include <gtest/gtest.h>

#include "experiment/plan/plan.h"
#include "experiment/spec/descriptor.h"
#include "experiment/spec/point_settings.h"
#include "experiment/spec/schema.h"

namespace occam {
namespace {

// Every typed key away from its default, on a scene planning accepts.
constexpr const char* kEveryKey = R"(
[experiment]
name = "typed"
seed = 7
description = "every key set"

[scene]
object = "procedural:sphere"
reflector = "torus"
reflector_center = [2.5, 0.25, 0.0]
reflector_radius = 0.9
eye_fov_y_deg = 14.5
eye_resolution = 24
rays = "refract"
eta = 0.7
exit = "tir_k"
back_face_resolution = 40
face_map_camera = "pinhole"
face_map_capture = "raster"
face_layer_pairs = 2
max_bounces = 3

[impostor]
camera = "pinhole"
resolution = 48
capture = "exact"

[intersect]
method = "dda"
device = "cpu"
stride_px = 1.5
thickness = 0.07
max_steps = 300
refine_steps = 5

[metrics]
ground_truth = false
reference_resolution = 96
band_width = 3.0
band_unit = "texels"
band_depth_jump = 0.2
hit_tolerance = 1.5
hit_tolerance_unit = "texels"
capture_error = false

[outputs]
images = false
)";

TEST(PointSettings, EveryTypedKeyReachesItsField) {
  const Plan plan = make_plan(parse_descriptor(kEveryKey, "typed.toml"));
  ASSERT_EQ(plan.points.size(), 1u);
  const PointSettings& s = plan.points[0].settings;
  EXPECT_EQ(s.scene.object, "procedural:sphere");
  EXPECT_EQ(s.scene.reflector, "torus");
  EXPECT_EQ(s.scene.reflector_center, glm::dvec3(2.5, 0.25, 0.0));
  EXPECT_DOUBLE_EQ(s.scene.reflector_radius, 0.9);
  EXPECT_DOUBLE_EQ(s.scene.eye_fov_y_deg, 14.5);
  EXPECT_EQ(s.scene.eye_resolution, 24);
  EXPECT_EQ(s.scene.rays, SecondaryKind::kRefract);
  EXPECT_DOUBLE_EQ(s.scene.eta, 0.7);
  EXPECT_EQ(s.scene.exit, ExitMethod::kTirK);
  EXPECT_EQ(s.scene.back_face_resolution, 40);
  EXPECT_EQ(s.scene.face_map_camera, "pinhole");
  EXPECT_EQ(s.scene.face_map_capture, CapturePath::kRaster);
  EXPECT_EQ(s.scene.face_layer_pairs, 2);
  EXPECT_EQ(s.scene.max_bounces, 3);
  EXPECT_EQ(s.impostor.camera, "pinhole");
  EXPECT_EQ(s.impostor.resolution, 48);
  EXPECT_EQ(s.impostor.capture, CapturePath::kExact);
  EXPECT_EQ(s.intersect.method, Method::kDda);
  EXPECT_EQ(s.intersect.device, Device::kCpu);
  EXPECT_FLOAT_EQ(s.intersect.knobs.stride_px, 1.5f);
  EXPECT_FLOAT_EQ(s.intersect.knobs.thickness, 0.07f);
  EXPECT_EQ(s.intersect.knobs.max_steps, 300);
  EXPECT_EQ(s.intersect.knobs.refine_steps, 5);
  EXPECT_FALSE(s.metrics.ground_truth);
  EXPECT_EQ(s.metrics.reference_resolution, 96);
  EXPECT_DOUBLE_EQ(s.metrics.band_width, 3.0);
  EXPECT_EQ(s.metrics.band_unit, LengthUnit::kTexels);
  EXPECT_DOUBLE_EQ(s.metrics.band_depth_jump, 0.2);
  EXPECT_DOUBLE_EQ(s.metrics.hit_tolerance, 1.5);
  EXPECT_EQ(s.metrics.hit_tolerance_unit, LengthUnit::kTexels);
  EXPECT_FALSE(s.metrics.capture_error);
  EXPECT_FALSE(s.outputs.images);
  EXPECT_EQ(s.experiment.seed, 7);
}

TEST(PointSettings, EyePathAndMotionKeysReachTheirFields) {
  const Plan plan = make_plan(parse_descriptor(R"(
[experiment]
name = "typed_frames"
[scene]
object = "procedural:sphere"
[scene.eye_path]
kind = "dolly"
frames = 3
from_scale = 0.9
to_scale = 1.25
[scene.motion]
kind = "wobble"
frames = 3
amplitude = 0.02
wavenumber = 4.0
rate = 0.5
[impostor]
resolution = 32
capture_policy = "every_k"
capture_every_k = 2
)",
                                               "typed_frames.toml"));
  ASSERT_EQ(plan.points.size(), 1u);
  const PointSettings& s = plan.points[0].settings;
  EXPECT_EQ(s.eye_path.kind, EyePathKind::kDolly);
  EXPECT_EQ(s.eye_path.frames, 3);
  EXPECT_DOUBLE_EQ(s.eye_path.from_scale, 0.9);
  EXPECT_DOUBLE_EQ(s.eye_path.to_scale, 1.25);
  EXPECT_EQ(s.motion.kind, MotionKind::kWobble);
  EXPECT_DOUBLE_EQ(s.motion.amplitude, 0.02);
  EXPECT_DOUBLE_EQ(s.motion.wavenumber, 4.0);
  EXPECT_DOUBLE_EQ(s.motion.rate, 0.5);
  EXPECT_EQ(s.impostor.capture_policy, CapturePolicy::kEveryK);
  EXPECT_EQ(s.impostor.capture_every_k, 2);
  // The frames planning made from them: a dolly of three eyes, every other frame captured.
  ASSERT_EQ(plan.points[0].frames.size(), 3u);
  EXPECT_NEAR(plan.points[0].frames[2].distance_ratio, 1.25, 1e-12);
  EXPECT_EQ(plan.points[0].frames[1].capture_frame, 0u);
  EXPECT_EQ(plan.points[0].frames[2].capture_frame, 2u);
  EXPECT_DOUBLE_EQ(plan.points[0].frames[1].wobble.amplitude, 0.02);
}

TEST(PointSettings, AKeyLeftOutOfThePointKeepsItsDefault) {
  // One frame: planning drops the capture policy's keys, and reflected rays drop the exit's.
  std::map<std::string, ParamValue> params = {{"scene.rays", std::string("reflect")},
                                              {"impostor.resolution", int64_t(64)},
                                              {"scene.eta", int64_t(2)}};
  const PointSettings s = read_point_settings(params);
  EXPECT_EQ(s.impostor.resolution, 64);
  EXPECT_EQ(s.impostor.capture_policy, CapturePolicy::kOnce);
  EXPECT_EQ(s.scene.exit, ExitMethod::kSingle);
  EXPECT_DOUBLE_EQ(s.scene.eta, 2.0);  // an integer given for a number key
  EXPECT_EQ(s.intersect.knobs.max_steps, IntersectParams{}.max_steps);
}

TEST(PointSettings, TheSchemaDefaultsAreTheFieldsInitialisers) {
  // The [scene] table and a default SceneSettings agree key by key, as the plan's base values
  // and a stage's fields must.
  std::map<std::string, ParamValue> defaults;
  for (const char* section : {"scene", "impostor", "intersect", "metrics", "outputs"})
    for (const ParamSpec& spec : find_section(section)->table.specs())
      defaults[std::string(section) + "." + spec.name] = spec.default_value;
  const PointSettings s = read_point_settings(defaults);
  const PointSettings initial;
  EXPECT_EQ(s.scene.eye, initial.scene.eye);
  EXPECT_EQ(s.scene.exit, initial.scene.exit);
  EXPECT_EQ(s.impostor.capture, initial.impostor.capture);
  EXPECT_EQ(s.intersect.method, Method::kCurve);
  EXPECT_EQ(s.metrics.truth, Truth::kEmbree);
  EXPECT_EQ(std::get<std::string>(defaults.at("scene.rays")), "reflect");
  EXPECT_EQ(std::get<std::string>(defaults.at("impostor.capture_policy")), "once");
  EXPECT_EQ(std::get<int64_t>(defaults.at("scene.eye_resolution")), initial.scene.eye_resolution);
}

}  // namespace
}  // namespace occam
