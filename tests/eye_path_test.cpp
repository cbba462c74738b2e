// Eye paths: the frames' eyes, one capture per point for all its frames (in the plan and in the
// manifest), per-frame metrics and the error-against-angle summary, and reruns that agree in
// every column that does not measure time.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "experiment/plan/eye_path.h"
#include "experiment/plan/plan.h"
#include "experiment/run/frame_summary.h"
#include "experiment/run/runner.h"
#include "experiment/spec/descriptor.h"
#include "experiment/spec/frame_sections.h"
#include "metrics/eye_angle_curve.h"
#include "store/store_layout.h"
#include "support/error_of.h"
#include "support/gpu.h"
#include "support/same_tables.h"

namespace occam {
namespace {

using testing::error_of;
using testing::expect_same_tables;

const std::string kOrbit = std::string(OCCAM_TEST_DATA) + "/eye_orbit.toml";

TEST(EyePath, AnOrbitOfFourFramesCapturesOncePerCamera) {
  const Plan plan = make_plan(read_descriptor(kOrbit));
  ASSERT_EQ(plan.points.size(), 2u);
  EXPECT_EQ(plan.stages[StageId::kCapture], 2u);  // one per camera, not one per frame
  EXPECT_EQ(plan.stages[StageId::kScene], 1u);
  EXPECT_EQ(plan.stages[StageId::kGroundTruth], 4u);  // one per frame, shared by both cameras
  EXPECT_EQ(plan.stages[StageId::kReference], 4u);
  EXPECT_EQ(plan.stages[StageId::kIntersection], 8u);
  const glm::dvec3 centre(2.2, 0, 0), placed(0.8, 1.5, 2.0);
  for (const Point& p : plan.points) {
    ASSERT_EQ(p.frames.size(), 4u);
    for (size_t f = 0; f < 4; ++f) {
      EXPECT_NEAR(p.frames[f].angle_deg, 10.0 * double(f), 1e-9) << f;
      EXPECT_NEAR(p.frames[f].distance_ratio, 1.0, 1e-12) << f;
      // About an axis through the reflector centre perpendicular to the eye's offset: the
      // distance kept, the rotation angle the eye angle.
      EXPECT_NEAR(glm::distance(p.frames[f].eye, centre), glm::distance(placed, centre), 1e-12);
      EXPECT_EQ(p.frames[f].key(StageId::kGroundTruth),
                plan.points[0].frames[f].key(StageId::kGroundTruth));
    }
    EXPECT_NEAR(glm::distance(p.frames[0].eye, placed), 0.0, 1e-12);
  }
  EXPECT_NE(plan.points[0].frames[0].key(StageId::kGroundTruth),
            plan.points[0].frames[1].key(StageId::kGroundTruth));
  // A given axis turns the eye about itself: about world up, the height stays and the eye angle
  // is below the rotation's where the offset leans on the axis.
  Descriptor d = read_descriptor(kOrbit);
  apply_override(d, "scene.eye_path.axis", glm::dvec3(0, 2, 0), {"test"});
  const Plan about_up = make_plan(d);
  const glm::dvec3 offset = placed - centre;
  const double lean = offset.y * offset.y / glm::dot(offset, offset);
  for (size_t f = 0; f < 4; ++f) {
    const Frame& frame = about_up.points[0].frames[f];
    EXPECT_NEAR(frame.eye.y, placed.y, 1e-12);
    const double cos_angle = lean + (1 - lean) * std::cos(glm::radians(10.0 * double(f)));
    EXPECT_NEAR(frame.angle_deg, glm::degrees(std::acos(cos_angle)), 1e-9);
  }
  EXPECT_NE(describe(plan, read_descriptor(kOrbit)).find("(4 frames, one capture)"),
            std::string::npos);
}

TEST(EyePath, WithoutAPathAPointHasOneFrameAndNoPathKeys) {
  Descriptor d = read_descriptor(kOrbit);
  const Plan with_path = make_plan(d);
  apply_override(d, "scene.eye_path.kind", std::string("none"), {"--set scene.eye_path.kind"});
  EXPECT_NE(error_of([&] { make_plan(d); }).find("key 'frames' of [scene.eye_path] is read by"),
            std::string::npos);
  for (const char* key : {"frames", "from_deg", "to_deg"})
    d.base.erase(kEyePathPrefix + std::string(key));
  const Plan plain = make_plan(d);
  ASSERT_EQ(plain.points.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    const Point& p = plain.points[i];
    ASSERT_EQ(p.frames.size(), 1u);
    EXPECT_FALSE(p.has_eye_path());
    EXPECT_EQ(p.canonical.find("eye_path"), std::string::npos) << p.canonical;
    // The path leaves the scene, and so the capture, as it was.
    EXPECT_EQ(p.capture_key, with_path.points[i].capture_key);
    EXPECT_EQ(p.scene_key, with_path.points[i].scene_key);
  }
}

TEST(EyePath, DollyLineAndListPlaceTheirEyes) {
  Descriptor d = read_descriptor(kOrbit);
  const glm::dvec3 centre(2.2, 0, 0), placed(0.8, 1.5, 2.0);
  apply_override(d, "scene.eye_path.kind", std::string("dolly"), {"test"});
  for (const char* key : {"from_deg", "to_deg"}) d.base.erase(kEyePathPrefix + std::string(key));
  apply_override(d, "scene.eye_path.from_scale", 1.0, {"test"});
  apply_override(d, "scene.eye_path.to_scale", 2.5, {"test"});
  const Plan dolly = make_plan(d);
  ASSERT_EQ(dolly.points[0].frames.size(), 4u);
  EXPECT_NEAR(dolly.points[0].frames[3].distance_ratio, 2.5, 1e-12);
  EXPECT_NEAR(dolly.points[0].frames[3].angle_deg, 0.0, 1e-6);
  EXPECT_NEAR(glm::distance(dolly.points[0].frames[3].eye, centre + 2.5 * (placed - centre)), 0,
              1e-12);

  for (const char* key : {"from_scale", "to_scale"})
    d.base.erase(kEyePathPrefix + std::string(key));
  apply_override(d, "scene.eye_path.kind", std::string("list"), {"test"});
  d.base.erase(std::string(kEyePathPrefix) + "frames");
  apply_override(d, "scene.eye_path.positions",
                 std::string("[0.8, 1.5, 2.0], [0.6, 1.5, 2.2]; [1.5, 1.5, 2.5]"), {"test"});
  const Plan list = make_plan(d);
  ASSERT_EQ(list.points[0].frames.size(), 3u);
  EXPECT_EQ(list.points[0].frames[2].eye, glm::dvec3(1.5, 1.5, 2.5));
  EXPECT_NEAR(list.points[0].frames[0].angle_deg, 0.0, 1e-6);
  EXPECT_GT(list.points[0].frames[1].angle_deg, 1.0);
  EXPECT_NE(error_of([] { parse_eye_positions("[1, 2, 3] x", {"test"}); }).find("unexpected 'x'"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_eye_positions("", {"test"}); }).find("no eye"), std::string::npos);
}

TEST(EyePath, FirstDropAngleInterpolatesBetweenTheFramesAroundTheCrossing) {
  // 0.90 at 0 degrees; 1 point lost between 10 (0.895) and 20 (0.885): at 15 degrees.
  const std::vector<CurveSample> curve = {{20, 0.885}, {0, 0.90}, {10, 0.895}, {30, 0.80}};
  ASSERT_TRUE(first_drop_angle(curve, 0.01).has_value());
  EXPECT_NEAR(*first_drop_angle(curve, 0.01), 15.0, 1e-9);
  EXPECT_NEAR(*first_drop_angle(curve, 0.05), 20.0 + 10.0 * (0.885 - 0.85) / 0.085, 1e-9);
  EXPECT_FALSE(first_drop_angle(curve, 0.2).has_value());
  EXPECT_FALSE(first_drop_angle({{0, 1.0}}, 0.01).has_value());
  // A frame with no value (NaN) is left out, not read as a drop.
  EXPECT_FALSE(first_drop_angle({{0, 1.0}, {5, std::nan("")}, {10, 0.999}}, 0.01).has_value());
}

TEST(EyePath, AFramesTimeIsItsCaptureAndOneCallOnItsRays) {
  const nlohmann::json frame = {
      {"capture_ms", 2.0}, {"submit_ms", 0.5}, {"ns_per_ray", 100.0}, {"rays", 1000}};
  EXPECT_DOUBLE_EQ(frame_ms(frame), 2.0 + 0.5 + 0.1);  // the call's fixed part is paid once
  nlohmann::json between = frame;
  between["capture_ms"] = 0.0;
  EXPECT_DOUBLE_EQ(frame_ms(between), 0.5 + 0.1);
}

class EyePathRun : public testing::GpuTest {};

TEST_F(EyePathRun, OneCaptureServesEveryFrameAndRerunsAgree) {
  const Descriptor d = read_descriptor(kOrbit);
  const Plan plan = make_plan(d);
  const auto root =
      std::filesystem::temp_directory_path() / ("occam_eye_path_" + std::to_string(::getpid()));
  RunOptions options;
  options.results_root = root / "a";
  const RunSummary run = run_experiment(d, plan, options);
  ASSERT_EQ(run.failed, 0u);
  EXPECT_EQ(run.ran[StageId::kCapture], 2u);
  EXPECT_EQ(run.ran[StageId::kGroundTruth], 4u);
  EXPECT_EQ(run.ran[StageId::kReference], 4u);
  EXPECT_EQ(run.ran[StageId::kIntersection], 8u);
  std::ifstream manifest_file(run.dir / store::kManifestFile);
  const nlohmann::json manifest = nlohmann::json::parse(manifest_file);
  EXPECT_EQ(manifest["stage_runs"]["capture"], 2);
  EXPECT_EQ(manifest["stage_runs"]["intersection"], 8);
  for (const Point& p : plan.points) {
    std::ifstream in(store::point_dir(run.dir, p.id) / store::kMetricsFile);
    const nlohmann::json m = nlohmann::json::parse(in);
    ASSERT_EQ(m["frames"].size(), 4u) << p.id;
    EXPECT_EQ(m["metrics"], [&] {  // the point's own metrics are its first frame's
      nlohmann::json first = m["frames"][0];
      for (const char* key :
           {"frame", "eye", "eye_angle_deg", "eye_distance_ratio", "capture_frame", "recaptured",
            "capture_ms", "frame_ms", "exact_bvh_ms", "exact_trace_ms"})
        first.erase(key);
      return first;
    }());
    for (size_t f = 0; f < 4; ++f) {
      // A frame's time: its capture, if any, and one call on its rays, fixed part included.
      const nlohmann::json& frame = m["frames"][f];
      EXPECT_NEAR(frame["frame_ms"].get<double>(),
                  frame["capture_ms"].get<double>() + frame["submit_ms"].get<double>() +
                      1e-6 * frame["ns_per_ray"].get<double>() * frame["rays"].get<double>(),
                  1e-9)
          << f;
      EXPECT_NEAR(m["frames"][f]["eye_angle_deg"].get<double>(), 10.0 * double(f), 1e-9);
      EXPECT_GT(m["frames"][f]["truth_hits"].get<size_t>(), 20u) << f;
      EXPECT_EQ(m["frames"][f]["capture_frame"], 0) << "the object stands still: one capture";
      EXPECT_EQ(m["frames"][f]["recaptured"], f == 0) << f;
    }
    // Each frame has its own rays: the reflection moves over the eye image.
    EXPECT_NE(m["frames"][0]["truth_hits"], m["frames"][3]["truth_hits"]);
    EXPECT_EQ(m["view"]["frames"], 4);
    EXPECT_DOUBLE_EQ(m["view"]["coverage_at_placement"].get<double>(),
                     m["frames"][0]["coverage"].get<double>());
  }
  std::ifstream frames_csv(run.dir / "frames.csv");
  EXPECT_EQ(size_t(std::count(std::istreambuf_iterator<char>(frames_csv), {}, '\n')), 1u + 8u);

  options.results_root = root / "b";
  expect_same_tables(run.dir, run_experiment(d, plan, options));
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace occam
