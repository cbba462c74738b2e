// A deforming object ([scene.motion] kind = "wobble"): frame 0 is the mesh as loaded, later
// frames ripple along the normals, each frame is its own scene (a BVH rebuilt per frame), and the
// impostor of a capture shows the shape of the frame it was captured at.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "experiment/plan/plan.h"
#include "experiment/run/runner.h"
#include "experiment/spec/descriptor.h"
#include "scene/procedural.h"
#include "scene/wobble.h"
#include "store/store_layout.h"
#include "support/gpu.h"

namespace occam {
namespace {

const std::string kWobbling = std::string(OCCAM_TEST_DATA) + "/wobbling_object.toml";

TEST(MotionWobble, FrameZeroIsTheMeshAndLaterFramesRipple) {
  const TriangleMesh mesh = make_sphere(1.0, 24, 12);
  const std::vector<glm::dvec3> normals = vertex_normals(mesh);
  const Wobble w{0.05, 6.0, 0.3};
  const TriangleMesh rest = wobbled(mesh, normals, w, 0);
  EXPECT_EQ(rest.positions, mesh.positions);
  EXPECT_EQ(rest.triangles, mesh.triangles);
  const TriangleMesh one = wobbled(mesh, normals, w, 1);
  const TriangleMesh two = wobbled(mesh, normals, w, 2);
  EXPECT_EQ(one.triangles, mesh.triangles);
  size_t moved = 0;
  double largest = 0;
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::dvec3 p(mesh.positions[i]);
    const double offset = glm::dot(glm::dvec3(one.positions[i]) - p, normals[i]);
    // Along the rest normal, by the ripple's offset from the rest shape.
    EXPECT_NEAR(offset, 0.05 * (std::sin(6.0 * p.y + 0.3) - std::sin(6.0 * p.y)), 1e-6) << i;
    EXPECT_NEAR(glm::length(glm::dvec3(one.positions[i]) - p), std::abs(offset), 1e-6) << i;
    moved += one.positions[i] != mesh.positions[i];
    largest = std::max(largest, std::abs(offset));
  }
  EXPECT_GT(moved, mesh.positions.size() / 2);
  // The largest offset a ripple of rate 0.3 reaches at frame 1 is 2 a sin(0.15).
  EXPECT_GT(largest, 0.9 * 2.0 * 0.05 * std::sin(0.15));
  EXPECT_LT(largest, 2.0 * 0.05 * std::sin(0.15) + 1e-6);
  EXPECT_NE(one.positions, two.positions);
  // A sphere's vertex normals point outward.
  EXPECT_NEAR(glm::dot(normals[mesh.positions.size() / 2],
                       glm::normalize(glm::dvec3(mesh.positions[mesh.positions.size() / 2]))),
              1.0, 1e-2);
}

TEST(MotionWobble, VerticesAtOnePositionMoveTogether) {
  // Two triangles of a fold, not welded: the shared edge's two copies must not tear apart.
  TriangleMesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {0.5f, 0.5f, 1}};
  mesh.triangles = {{0, 1, 2}, {3, 5, 4}};
  const std::vector<glm::dvec3> normals = vertex_normals(mesh);
  EXPECT_EQ(normals[1], normals[3]);
  EXPECT_EQ(normals[2], normals[4]);
  EXPECT_NE(normals[0], normals[5]);  // one triangle each: their own face normals
  const TriangleMesh moved = wobbled(mesh, normals, {0.1, 3.0, 0.7}, 2);
  EXPECT_EQ(moved.positions[1], moved.positions[3]);
  EXPECT_EQ(moved.positions[2], moved.positions[4]);
  EXPECT_NE(moved.positions[2], mesh.positions[2]);
}

TEST(MotionWobble, EachFrameIsItsOwnSceneAndCapturesFollowThePolicy) {
  const Plan plan = make_plan(read_descriptor(kWobbling));
  ASSERT_EQ(plan.points.size(), 2u);
  for (const Point& p : plan.points) {
    ASSERT_EQ(p.frames.size(), 4u);
    EXPECT_EQ(p.frames[0].key(StageId::kScene), p.scene_key);  // frame 0: the mesh as loaded
    std::set<std::string> scenes;
    for (const Frame& f : p.frames) scenes.insert(f.key(StageId::kScene));
    EXPECT_EQ(scenes.size(), 4u);
    EXPECT_EQ(p.params.count("scene.motion.translate"), 0u);  // a rigid key: not this kind's
    EXPECT_EQ(p.params.count("scene.motion.amplitude"), 1u);
  }
  EXPECT_EQ(plan.stages[StageId::kScene], 4u);  // shared by the two policies
  EXPECT_EQ(plan.stages[StageId::kCapture], 4u);
  EXPECT_EQ(plan.stages[StageId::kGroundTruth], 4u);
}

TEST(MotionWobble, ASweptKindDropsTheOtherKindsKeys) {
  const Plan plan =
      make_plan(read_descriptor(std::string(OCCAM_TEST_DATA) + "/rigid_or_wobble.toml"));
  ASSERT_EQ(plan.points.size(), 2u);
  for (const Point& p : plan.points) {
    const bool rigid = p.text("scene.motion.kind") == "rigid";
    EXPECT_EQ(p.params.count("scene.motion.translate"), rigid ? 1u : 0u);
    EXPECT_EQ(p.params.count("scene.motion.amplitude"), rigid ? 0u : 1u);
    EXPECT_EQ(p.frames.size(), 3u);
    EXPECT_EQ(p.frames[2].wobble_frame, rigid ? 0u : 2u);
    EXPECT_EQ(p.frames[2].pose == glm::dmat4(1.0), !rigid);
  }
}

class MotionWobbleRun : public testing::GpuTest {};

TEST_F(MotionWobbleRun, EveryFrameRebuildsItsBvhAndAStaleImpostorLosesCoverage) {
  const Descriptor d = read_descriptor(kWobbling);
  const Plan plan = make_plan(d);
  const auto root =
      std::filesystem::temp_directory_path() / ("occam_wobble_" + std::to_string(::getpid()));
  RunOptions options;
  options.results_root = root;
  const RunSummary run = run_experiment(d, plan, options);
  ASSERT_EQ(run.failed, 0u);
  EXPECT_EQ(run.ran[StageId::kScene], 4u);
  std::map<std::string, nlohmann::json> by_policy;
  for (const Point& p : plan.points) {
    std::ifstream in(store::point_dir(run.dir, p.id) / store::kMetricsFile);
    by_policy[p.text("impostor.capture_policy")] = nlohmann::json::parse(in);
  }
  const nlohmann::json& every = by_policy.at("every_frame");
  const nlohmann::json& once = by_policy.at("once");
  EXPECT_EQ(every["budget"]["captures"], 4);
  EXPECT_EQ(once["budget"]["captures"], 1);
  for (size_t f = 0; f < 4; ++f) {
    EXPECT_GT(every["frames"][f]["exact_bvh_ms"].get<double>(), 0.0) << f;
    EXPECT_EQ(every["frames"][f]["truth_hits"], once["frames"][f]["truth_hits"]) << f;
  }
  // Frame 0 shares its capture; by frame 3 the ripple has left the first impostor behind.
  EXPECT_EQ(once["frames"][0]["coverage"], every["frames"][0]["coverage"]);
  EXPECT_LT(once["frames"][3]["coverage"].get<double>(),
            every["frames"][3]["coverage"].get<double>());
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace occam
