// A moving object under each capture policy: the plan captures at the frames each policy names
// and shares what the policies share, each frame's truth is traced on the moved object, error
// builds up between captures, and reruns agree in every non-timing column.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "cameras/registry.h"
#include "experiment/plan/capture_estimate.h"
#include "experiment/plan/motion.h"
#include "experiment/plan/plan.h"
#include "experiment/run/runner.h"
#include "experiment/spec/descriptor.h"
#include "impostor/placement.h"
#include "store/store_layout.h"
#include "support/gpu.h"
#include "support/same_tables.h"

namespace occam {
namespace {

const std::string kMoving = std::string(OCCAM_TEST_DATA) + "/moving_object.toml";

std::string policy_of(const Point& p) {
  const std::string policy = p.text("impostor.capture_policy");
  return policy == "every_k" ? "every_" + std::to_string(p.integer("impostor.capture_every_k"))
                             : policy;
}

// A pinhole impostor at (0, 0, 3) looking at the unit sphere at the origin, 64 texels wide.
std::unique_ptr<Camera<double>> pinhole_at_z3() {
  return make_camera<double>("pinhole", place_camera_at("pinhole", {0, 0, 3}, {{0, 0, 0}, 1}, 64));
}

TEST(Motion, ScreenMotionIsTheLargestTexelDisplacement) {
  const auto camera = pinhole_at_z3();
  const std::vector<glm::dvec3> then = {{0, 0, 0}, {0.5, 0, 0}};
  EXPECT_EQ(screen_motion_texels(*camera, then, then), 0.0);
  // Moving across the view at a fixed depth moves a pinhole's image linearly.
  const auto one = screen_motion_texels(*camera, then, {{0, 0, 0}, {0.6, 0, 0}});
  const auto two = screen_motion_texels(*camera, then, {{0.2, 0, 0}, {0.5, 0, 0}});
  ASSERT_TRUE(one && two);
  EXPECT_GT(*one, 1.0);
  EXPECT_NEAR(*two, 2.0 * *one, 1e-9);
  // Behind the camera: no estimate.
  EXPECT_FALSE(screen_motion_texels(*camera, then, {{0, 0, 0}, {0, 0, 5}}));
}

TEST(Motion, OnErrorCapturesWhenTheEstimatePassesTheThreshold) {
  const auto camera = pinhole_at_z3();
  const std::vector<glm::dvec3> start = {{0, 0, 0}};
  const double step = *screen_motion_texels(*camera, start, {{0.05, 0, 0}});
  std::vector<Frame> frames(8);
  const auto vertices_at = [](size_t f) {
    // Frame 6 jumps behind the camera: it captures, being beyond any estimate.
    return std::vector<glm::dvec3>{f == 6 ? glm::dvec3(0, 0, 5) : glm::dvec3(0.05 * f, 0, 0)};
  };
  plan_on_error_captures(frames, 2.5 * step, vertices_at, [](size_t) { return pinhole_at_z3(); });
  const std::vector<size_t> expected = {0, 0, 0, 3, 3, 3, 6, 7};
  for (size_t f = 0; f < frames.size(); ++f) EXPECT_EQ(frames[f].capture_frame, expected[f]) << f;
  EXPECT_NEAR(*frames[2].capture_motion_texels, 2.0 * step, 1e-9);
  EXPECT_NEAR(*frames[3].capture_motion_texels, 3.0 * step, 1e-9);
  EXPECT_FALSE(frames[6].capture_motion_texels);
}

TEST(Motion, CaptureFramesFollowThePolicy) {
  EXPECT_EQ(capture_frame_of(5, CapturePolicy::kOnce, 4), 0u);
  EXPECT_EQ(capture_frame_of(5, CapturePolicy::kEveryFrame, 4), 5u);
  EXPECT_EQ(capture_frame_of(5, CapturePolicy::kEveryK, 2), 4u);
  EXPECT_EQ(capture_frame_of(3, CapturePolicy::kEveryK, 4), 0u);
  EXPECT_EQ(capture_frame_of(4, CapturePolicy::kEveryK, 4), 4u);
}

TEST(Motion, EachPolicyCapturesAtItsFramesAndPoliciesShareCaptures) {
  const Plan plan = make_plan(read_descriptor(kMoving));
  ASSERT_EQ(plan.points.size(), 5u);
  const std::map<std::string, size_t> expected = {
      {"once", 1}, {"every_frame", 6}, {"every_2", 3}, {"every_4", 2}};
  for (const Point& p : plan.points) {
    ASSERT_EQ(p.frames.size(), 6u);
    std::set<std::string> captures;
    for (const Frame& f : p.frames) captures.insert(f.key(StageId::kCapture));
    if (policy_of(p) == "on_error") {
      // It captures where its estimate passed 8 texels, and only there.
      size_t recaptures = 0;
      for (size_t f = 1; f < 6; ++f) {
        ASSERT_TRUE(p.frames[f].capture_motion_texels) << f;
        const bool captured = p.frames[f].capture_frame == f;
        EXPECT_EQ(captured, *p.frames[f].capture_motion_texels > 8.0)
            << f << ": " << *p.frames[f].capture_motion_texels;
        recaptures += captured;
      }
      EXPECT_GT(recaptures, 0u);
      EXPECT_LT(recaptures, 5u);
      EXPECT_EQ(captures.size(), recaptures + 1);
      continue;
    }
    EXPECT_EQ(captures.size(), expected.at(policy_of(p))) << policy_of(p);
    // The first frame's pose is the object as loaded: its capture is the scene's.
    EXPECT_EQ(p.frames[0].key(StageId::kScene), p.scene_key);
    EXPECT_NE(p.frames[5].key(StageId::kScene), p.scene_key);
  }
  const std::string plan_text = describe(plan, read_descriptor(kMoving));
  EXPECT_NE(plan_text.find("(6 frames, 3 captures)"), std::string::npos) << plan_text;
  EXPECT_NE(plan_text.find("(6 frames, one capture)"), std::string::npos) << plan_text;
  // Frame f's capture is the same for every policy that captures at f: six poses, six captures.
  EXPECT_EQ(plan.stages[StageId::kCapture], 6u);
  EXPECT_EQ(plan.stages[StageId::kScene], 6u);        // the object at each pose, a BVH each
  EXPECT_EQ(plan.stages[StageId::kGroundTruth], 6u);  // shared by the four policies
  EXPECT_EQ(plan.stages[StageId::kIntersection], 30u);
  // The last pose: turned 30 degrees about y and moved up 0.3.
  const glm::dvec4 x = plan.points[0].frames[5].pose * glm::dvec4(1, 0, 0, 1);
  EXPECT_NEAR(x.x, std::cos(glm::radians(30.0)), 1e-12);
  EXPECT_NEAR(x.y, 0.3, 1e-12);
  EXPECT_NEAR(x.z, -std::sin(glm::radians(30.0)), 1e-12);
}

class MotionRun : public testing::GpuTest {};

TEST_F(MotionRun, ErrorBuildsUpBetweenCapturesAndRerunsAgree) {
  const Descriptor d = read_descriptor(kMoving);
  const Plan plan = make_plan(d);
  const auto root =
      std::filesystem::temp_directory_path() / ("occam_motion_" + std::to_string(::getpid()));
  RunOptions options;
  options.results_root = root / "a";
  const RunSummary run = run_experiment(d, plan, options);
  ASSERT_EQ(run.failed, 0u);
  EXPECT_EQ(run.ran[StageId::kCapture], 6u);
  EXPECT_EQ(run.ran[StageId::kScene], 6u);
  std::ifstream manifest_file(run.dir / store::kManifestFile);
  EXPECT_EQ(nlohmann::json::parse(manifest_file)["stage_runs"]["capture"], 6);
  std::map<std::string, nlohmann::json> by_policy;
  for (const Point& p : plan.points) {
    std::ifstream in(store::point_dir(run.dir, p.id) / store::kMetricsFile);
    by_policy[policy_of(p)] = nlohmann::json::parse(in);
    // Each frame's images for a person to look at.
    for (const char* frame : {"000", "005"})
      for (const char* image : {"reflection.png", "truth.png", "error.png"})
        EXPECT_TRUE(std::filesystem::exists(run.dir / p.id / "frames" / frame / image))
            << p.id << " " << frame << " " << image;
  }
  const nlohmann::json& every = by_policy["every_frame"];
  const nlohmann::json& once = by_policy["once"];
  EXPECT_EQ(every["budget"]["captures"], 6);
  EXPECT_EQ(once["budget"]["captures"], 1);
  EXPECT_EQ(by_policy["every_2"]["budget"]["captures"], 3);
  EXPECT_EQ(by_policy["every_2"]["budget"]["every_k"], 2);
  for (size_t f = 0; f < 6; ++f) {
    const nlohmann::json& a = every["frames"][f];
    const nlohmann::json& b = once["frames"][f];
    // The same frame, the same truth: only the impostor differs.
    EXPECT_EQ(a["truth_hits"], b["truth_hits"]) << f;
    EXPECT_GT(a["exact_bvh_ms"].get<double>(), 0.0) << f;
    EXPECT_EQ(b["recaptured"], f == 0) << f;
    EXPECT_EQ(b["capture_ms"].get<double>() > 0, f == 0) << f;
    // A fresh capture answers each frame about as well as the first; the first impostor does
    // not follow the object.
    EXPECT_GT(a["coverage"].get<double>(), 0.85) << f;
    if (f > 0) {
      EXPECT_LT(b["coverage"].get<double>(), a["coverage"].get<double>() - 0.1) << f;
    }
  }
  EXPECT_NE(every["frames"][0]["truth_hits"], every["frames"][5]["truth_hits"]);  // it moved
  EXPECT_LT(once["budget"]["coverage_worst"].get<double>(),
            by_policy["every_4"]["budget"]["coverage_worst"].get<double>() + 1e-12);
  EXPECT_LT(by_policy["every_4"]["budget"]["coverage_mean"].get<double>(),
            by_policy["every_2"]["budget"]["coverage_mean"].get<double>());
  EXPECT_LT(by_policy["every_2"]["budget"]["coverage_mean"].get<double>(),
            every["budget"]["coverage_mean"].get<double>());
  // on_error records its estimate per frame and keeps more coverage than capturing once.
  const nlohmann::json& on_error = by_policy["on_error"];
  EXPECT_EQ(on_error["budget"]["on_error_texels"], 8.0);
  EXPECT_GT(on_error["frames"][1]["capture_motion_texels"].get<double>(), 0.0);
  EXPECT_GT(on_error["budget"]["coverage_mean"].get<double>(),
            once["budget"]["coverage_mean"].get<double>());

  options.results_root = root / "b";
  testing::expect_same_tables(run.dir, run_experiment(d, plan, options));
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace occam
