// The glass's face maps by depth peeling on Vulkan (refract/glass_face_raster.h) against their
// exact capture (refract/glass_face_map.h), through every registered camera with raster capture.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiment/plan/plan.h"
#include "experiment/plan/refraction_keys.h"
#include "experiment/run/runner.h"
#include "experiment/spec/descriptor.h"
#include "impostor/placement.h"
#include "metrics/impostor_compare.h"
#include "reflect/reflector_setup.h"
#include "refract/glass_face_raster.h"
#include "refract/refraction_rays.h"
#include "store/store_layout.h"
#include "support/gpu.h"

namespace occam {
namespace {

class GlassFaceRaster : public testing::GpuTest {};

// A glass torus seen nearly edge on, so that texels cross it up to four times: each peeled layer
// holds the exact crossing's depth and outward normal.
TEST_F(GlassFaceRaster, EveryPeeledLayerIsTheExactCrossing) {
  const Reflector torus = make_reflector("torus", {2.2, 0, 0}, 0.8);
  const auto glass = glass_of(torus);
  const BoundingSphere bounds = glass_bounds(torus);
  const glm::dvec3 eye = default_refraction_eye();
  const int resolution = 128, layers = 4;
  size_t cameras = 0;
  for (const CameraEntry& entry : camera_registry()) {
    const auto probe = make_camera<float>(entry, place_camera_at(entry.name, eye, bounds, 16));
    if (!probe->caps().raster_capture) continue;
    ++cameras;
    SCOPED_TRACE(std::string(entry.name));
    const bool subdivided = !probe->caps().lines_image_to_lines;
    const auto peeled =
        raster_glass_faces(context(), torus.mesh, bounds, eye, resolution, layers, entry.name);
    ASSERT_EQ(peeled.size(), size_t(layers));
    for (int layer = 0; layer < layers; ++layer) {
      SCOPED_TRACE("layer " + std::to_string(layer));
      const auto exact = capture_glass_faces(*glass, bounds, eye, resolution, layer, entry.name);
      const ImpostorImage& r = peeled[size_t(layer)]->image();
      const ImpostorAgreement a = compare(r, exact->image());
      ASSERT_GT(a.reference_covered, layer < 2 ? 2000u : 150u);
      EXPECT_GT(a.coverage_agreement, subdivided ? 0.98 : 0.995);
      EXPECT_LT(a.both_p99, subdivided ? 5e-2 : 1e-3);
      size_t outward = 0;
      for (size_t t = 0; t < r.size(); ++t)
        outward += r.covered(t) && exact->image().covered(t) &&
                   glm::dot(glm::vec3(r.normal[t]), glm::vec3(exact->image().normal[t])) > 0.0f;
      EXPECT_GT(double(outward), 0.99 * double(a.both_covered));
    }
  }
  EXPECT_GE(cameras, 3u);  // pinhole, SPOC, graph at least
}

TEST_F(GlassFaceRaster, NoLayerIsRefused) {
  const Reflector sphere = make_reflector("sphere", {2.2, 0, 0}, 0.8);
  EXPECT_THROW(raster_glass_faces(context(), glass_mesh(sphere), glass_bounds(sphere),
                                  default_refraction_eye(), 32, 0, "pinhole"),
               Error);
}

TEST(FaceMapCamera, AnUnknownCameraIsAnErrorAtTheKey) {
  try {
    check_face_map_camera("spocc", CapturePath::kRaster, {"glass.toml", 9});
    FAIL() << "accepted an unknown camera";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("glass.toml:9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown camera 'spocc'"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(check_face_map_camera("graph", CapturePath::kRaster, {"glass.toml", 9}));
}

// A pinhole point whose face maps go through a SPOC keeps the SPOC's keys, and they are the
// refraction's: two SPOC settings are two refractions and ground truths, not one shared, of one
// scene (the object loaded once).
TEST(FaceMapCamera, ItsKeysStayWithThePointAndItsScene) {
  Descriptor d = read_descriptor(std::string(OCCAM_TEST_DATA) + "/sweep_stride.toml");
  d.axes.clear();
  const auto set = [&](const std::string& key, const ParamValue& v) {
    apply_override(d, key, v, {"--set " + key});
  };
  set("impostor.camera", std::string("pinhole"));
  set("scene.rays", std::string("refract"));
  set("scene.exit", std::string("back_search"));
  set("scene.face_map_camera", std::string("spoc"));
  SweepAxis displacement;
  displacement.keys = {"spoc.displacement"};
  displacement.where = {"test", 1};
  for (double v : {0.3, 0.5}) displacement.values.push_back({{v, {"test"}}});
  d.axes.push_back(displacement);
  const Plan plan = make_plan(d);
  ASSERT_EQ(plan.points.size(), 2u);
  EXPECT_EQ(plan.points[0].scene_key, plan.points[1].scene_key);
  EXPECT_NE(plan.points[0].frames[0].key(StageId::kRefraction),
            plan.points[1].frames[0].key(StageId::kRefraction));
  EXPECT_NE(plan.points[0].frames[0].key(StageId::kGroundTruth),
            plan.points[1].frames[0].key(StageId::kGroundTruth));
  for (const Point& p : plan.points) EXPECT_EQ(p.params.count("spoc.displacement"), 1u);
  set("scene.exit", std::string("exact"));  // no face maps: the SPOC axis does nothing
  EXPECT_THROW(make_plan(d), Error);
}

// Refraction through a glass sphere with the face maps peeled on Vulkan through the point's own
// SPOC (its bump profile, from the descriptor's SPOC keys): the exits land within a texel of the
// exact ones, as with exact pinhole maps.
TEST_F(GlassFaceRaster, AnExperimentsFaceMapsThroughItsSpoc) {
  Descriptor d = read_descriptor(std::string(OCCAM_TEST_DATA) + "/sweep_stride.toml");
  d.axes.clear();
  const auto set = [&](const std::string& key, const ParamValue& v) {
    apply_override(d, key, v, {"--set " + key});
  };
  set("impostor.camera", std::string("spoc"));
  set("spoc.profile", std::string("bump"));
  set("spoc.displacement", 0.5);
  set("spoc.falloff_radius", 3.0);
  set("scene.object", std::string("procedural:sphere"));
  set("scene.rays", std::string("refract"));
  set("scene.exit", std::string("tir_k"));
  set("scene.face_map_camera", std::string("spoc"));
  set("scene.face_map_capture", std::string("raster"));
  const Plan plan = make_plan(d);
  ASSERT_EQ(plan.points.size(), 1u);
  EXPECT_EQ(plan.points[0].text("scene.face_map_camera"), "spoc");
  RunOptions options;
  options.results_root =
      std::filesystem::temp_directory_path() / ("occam_face_raster_" + std::to_string(::getpid()));
  const RunSummary run = run_experiment(d, plan, options);
  ASSERT_EQ(run.failed, 0u);
  std::ifstream in(store::point_dir(run.dir, plan.points[0].id) / store::kMetricsFile);
  const nlohmann::json r = nlohmann::json::parse(in).at("refraction");
  EXPECT_GT(r["compared"].get<size_t>(), 500u);
  EXPECT_EQ(r["bounce_agree"], r["bounce_compared"]);
  EXPECT_LT(r["exit_point_p99"].get<double>(), 0.03);  // texels of 1.6 / 256 bounding radii
  EXPECT_LT(r["no_ray"].get<double>(), 0.01 * r["glass_pixels"].get<double>());
  std::filesystem::remove_all(options.results_root);
}

}  // namespace
}  // namespace occam
