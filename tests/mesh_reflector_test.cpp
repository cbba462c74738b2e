// A real mesh as the reflector (reflect/reflector_setup.h): scaled about its centre, a mirror in
// the experiment and, as solid glass, a refractor whose paths reflect totally inside.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiment/plan/plan.h"
#include "experiment/run/runner.h"
#include "experiment/spec/descriptor.h"
#include "reflect/reflector_setup.h"
#include "store/store_layout.h"
#include "support/gpu.h"

namespace occam {
namespace {

const std::string kWuson = "assimp:PLY/Wuson.ply";

TEST(MeshReflector, ScaledToItsRadiusAboutItsCentre) {
  const glm::dvec3 centre{2.2, -0.3, 0.4};
  const Reflector r = make_reflector(kWuson, centre, 0.8);
  ASSERT_EQ(r.shape, ReflectorShape::kMesh);
  ASSERT_GT(r.mesh.triangles.size(), 1000u);
  const BoundingSphere b = r.mesh.bounding_sphere();
  EXPECT_LT(glm::distance(b.center, centre), 1e-3);
  EXPECT_NEAR(b.radius, 0.8, 1e-3);
  // The second is the first's mesh again, placed anew.
  const Reflector again = make_reflector(kWuson, {0, 0, 0}, 2.0);
  ASSERT_EQ(again.mesh.positions.size(), r.mesh.positions.size());
  EXPECT_NEAR(again.mesh.bounding_sphere().radius, 2.0, 3e-3);
}

TEST(MeshReflector, AMissingMeshIsAnErrorAtTheKey) {
  try {
    check_reflector("/no/such/glass.ply", {"glass.toml", 7});
    FAIL() << "accepted a missing mesh";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("glass.toml:7"), std::string::npos) << what;
    EXPECT_NE(what.find("key 'scene.reflector'"), std::string::npos) << what;
    EXPECT_NE(what.find("\"sphere\", \"plane\", \"torus\""), std::string::npos) << what;
  }
  EXPECT_NO_THROW(check_reflector("torus", {"glass.toml", 7}));
  EXPECT_NO_THROW(check_reflector(kWuson, {"glass.toml", 7}));
}

class MeshReflectorExperiment : public testing::GpuTest {};

// A cube as a mirror and the Wuson as glass: the mirror shows the object; through the glass the
// exact exit takes every path's internal reflections, tir_k nearly every one and back_search (which
// follows none) fewer.
TEST_F(MeshReflectorExperiment, AMirrorCubeAndAGlassWuson) {
  Descriptor d = read_descriptor(std::string(OCCAM_TEST_DATA) + "/sweep_stride.toml");
  d.axes.clear();
  const auto set = [&](const std::string& key, const ParamValue& v) {
    apply_override(d, key, v, {"--set " + key});
  };
  set("impostor.camera", std::string("pinhole"));
  set("scene.object", kWuson);
  set("scene.eye_resolution", int64_t(64));
  // A cube's face turned to the object mirrors it as a plane would.
  set("scene.reflector", std::string("assimp:PLY/cube.ply"));
  set("scene.eye", glm::dvec3(1.2, 0.3, 0.5));
  const Plan mirror = make_plan(d);
  ASSERT_EQ(mirror.points.size(), 1u);
  EXPECT_TRUE(mirror.warnings.empty()) << mirror.warnings.front();
  set("scene.reflector", kWuson);
  set("scene.eye", default_refraction_eye());
  set("scene.rays", std::string("refract"));
  SweepAxis exits;
  exits.keys = {"scene.exit"};
  exits.where = {"test", 1};
  for (const char* e : {"exact", "back_search", "tir_k"})
    exits.values.push_back({{std::string(e), {"test"}}});
  d.axes.push_back(exits);
  const Plan glass = make_plan(d);
  ASSERT_EQ(glass.points.size(), 3u);
  EXPECT_EQ(glass.stages[StageId::kRefraction], 3u);
  RunOptions options;
  options.results_root = std::filesystem::temp_directory_path() /
                         ("occam_mesh_reflector_" + std::to_string(::getpid()));
  const auto metrics = [&](const RunSummary& run, const Point& p) {
    std::ifstream in(store::point_dir(run.dir, p.id) / store::kMetricsFile);
    return nlohmann::json::parse(in);
  };
  const RunSummary mirrored = run_experiment(d, mirror, options);
  ASSERT_EQ(mirrored.failed, 0u);
  EXPECT_GT(metrics(mirrored, mirror.points[0])["metrics"]["truth_hits"].get<size_t>(), 100u);
  const RunSummary run = run_experiment(d, glass, options);
  ASSERT_EQ(run.failed, 0u);
  std::map<std::string, double> agree;
  for (const Point& p : glass.points) {
    const nlohmann::json r = metrics(run, p).at("refraction");
    const std::string exit = p.text("scene.exit");
    ASSERT_GT(r["bounce_compared"].get<size_t>(), 500u) << exit;
    EXPECT_GT(r["tir_truth"].get<size_t>(), 0u) << exit;  // the bounce limit ends some paths
    agree[exit] = r["bounce_agree"].get<double>() / r["bounce_compared"].get<double>();
  }
  EXPECT_EQ(agree["exact"], 1.0);
  EXPECT_GE(agree["tir_k"], 0.9);
  EXPECT_LT(agree["back_search"], agree["tir_k"]);
  std::filesystem::remove_all(options.results_root);
}

}  // namespace
}  // namespace occam
