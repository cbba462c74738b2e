// Solid glass in experiments: the refraction stage is planned only for refracted rays, an exact
// exit needs a solid, the exit rays are answered by the impostor methods as any rays are, and
// a run records each exit method's error against the exact path.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include "experiment/plan/plan.h"
#include "experiment/run/runner.h"
#include "experiment/spec/descriptor.h"
#include "groundtruth/embree_tracer.h"
#include "impostor/impostor.h"
#include "intersect/cpu_intersect.h"
#include "reflect/reflector_setup.h"
#include "refract/back_search_exit.h"
#include "refract/refraction_rays.h"
#include "refract/tir_k_exit.h"
#include "refract/wyman05_exit.h"
#include "scene/procedural.h"
#include "store/store_layout.h"
#include "support/gpu.h"

namespace occam {
namespace {

const std::string kSweep = std::string(OCCAM_TEST_DATA) + "/sweep_stride.toml";

Descriptor refraction_descriptor(const std::string& exit) {
  Descriptor d = read_descriptor(kSweep);
  d.axes.clear();
  apply_override(d, "impostor.camera", std::string("pinhole"), {"--set impostor.camera"});
  apply_override(d, "scene.rays", std::string("refract"), {"--set scene.rays"});
  apply_override(d, "scene.exit", exit, {"--set scene.exit"});
  return d;
}

TEST(RefractionPlan, OnlyRefractedRaysCarryExitKeysAndTheStage) {
  Descriptor reflect = read_descriptor(kSweep);
  const size_t points = make_plan(reflect).points.size();
  SweepAxis exits;
  exits.keys = {"scene.exit"};
  exits.where = {"test", 1};
  for (const char* e : {"single", "exact"}) exits.values.push_back({{std::string(e), {"test"}}});
  reflect.axes.push_back(exits);
  const Plan reflected = make_plan(reflect);
  EXPECT_EQ(reflected.points.size(), points);  // the exit axis does nothing to reflected rays
  EXPECT_EQ(reflected.stages[StageId::kRefraction], 0u);
  for (const Point& p : reflected.points) {
    EXPECT_EQ(p.params.count("scene.exit"), 0u);
    EXPECT_EQ(p.params.count("scene.max_bounces"), 0u);
  }
  Descriptor refract = refraction_descriptor("single");
  refract.axes.push_back(exits);
  const Plan refracted = make_plan(refract);
  ASSERT_EQ(refracted.points.size(), 2u);
  EXPECT_EQ(refracted.stages[StageId::kRefraction], 2u);  // one per exit method
  for (const Point& p : refracted.points) EXPECT_EQ(p.integer("scene.max_bounces"), 4);
}

TEST(RefractionPlan, AnExactExitThroughAPlaneIsRefused) {
  Descriptor d = refraction_descriptor("exact");
  apply_override(d, "scene.reflector", std::string("plane"), {"--set scene.reflector"});
  try {
    make_plan(d);
    FAIL() << "planned an exact exit through a plane";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'scene.exit'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--set scene.exit"), std::string::npos) << e.what();
  }
}

// Index 1: the exact exit rays lie on the eye rays, and every impostor method answers them as it
// answers the straight eye rays from the same points: a method cannot tell a refracted ray from
// any other.
TEST(RefractionRays, IndexOneExitRaysAreAnsweredAsTheStraightRays) {
  Scene scene;
  scene.objects.push_back({"object", make_sphere(1.0, 96, 48)});
  const EmbreeTracer tracer(scene);
  Reflector glass = make_reflector("sphere", {2.2, 0, 0}, 0.8);
  Eye eye;
  eye.position = default_refraction_eye();
  eye.look_at = glass.center;
  eye.fov_y_deg = 12.0;
  const int resolution = 48;
  SolidRefractionParams index_one;
  index_one.index = 1.0;
  const RefractionPaths paths = trace_refraction_paths(
      glass, eye, resolution, index_one, [&](const Ray& r) { return tracer.trace(r); });
  const SecondaryRays exit = exact_exit_rays(paths).rays;
  ASSERT_GT(exit.rays.size(), 1000u);
  const auto camera = eye_camera(eye, resolution);
  std::vector<Ray> straight;
  for (size_t i = 0; i < exit.rays.size(); ++i) {
    const glm::dvec3 d = eye_pixel_ray(*camera, exit.pixel[i]).direction;
    EXPECT_LT(glm::distance(exit.rays[i].direction, d), 1e-12);
    straight.push_back({exit.rays[i].origin, d});
  }
  const Impostor impostor = capture_impostor(
      ImpostorDescription("pinhole", scene.bounding_sphere(), ImpostorPlacement::at(glass.center),
                          96, CapturePath::kExact),
      scene, {.tracer = &tracer});
  size_t methods = 0;
  for (Method m : kAllMethods) {
    if (answers_from_cube(m) || !method_supports(m, impostor.camera_f().caps())) continue;
    ++methods;
    std::vector<RayOutcome> a(exit.rays.size()), b(straight.size());
    intersect_cpu(m, impostor.target(), {}, exit.rays, a);
    intersect_cpu(m, impostor.target(), {}, straight, b);
    size_t hits = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].reason, b[i].reason) << method_name(m) << " ray " << i;
      EXPECT_LT(glm::distance(glm::dvec3(a[i].position), glm::dvec3(b[i].position)), 1e-5);
      hits += a[i].hit();
    }
    EXPECT_GT(hits, a.size() / 4) << method_name(m);
  }
  EXPECT_GE(methods, 4u);
}

// Index 1 through every exit method: each ray lies on its eye ray's line (1e-6) and goes its
// way (1e-12), the glass bending nothing.
TEST(RefractionRays, IndexOneEveryExitMethodIsTheStraightPath) {
  const Reflector glass = make_reflector("sphere", {2.2, 0, 0}, 0.8);
  Eye eye;
  eye.position = default_refraction_eye();
  eye.look_at = glass.center;
  eye.fov_y_deg = 20.0;
  const int resolution = 48;
  SolidRefractionParams index_one;
  index_one.index = 1.0;
  const auto surface = glass_of(glass);
  const auto capture = [&](int layer) {
    return capture_glass_faces(*surface, glass_bounds(glass), eye.position, 128, layer);
  };
  const auto map = capture(kBackFaces), front = capture(kFrontFaces);
  const std::vector<const GlassFaceMap*> layers{front.get(), map.get()};
  const auto camera = eye_camera(eye, resolution);
  for (ExitMethod m : kAllExitMethods) {
    SecondaryRays rays;
    if (m == ExitMethod::kSingle)
      rays = make_secondary_rays(glass, eye, resolution, SecondaryKind::kRefract, 1.0);
    if (m == ExitMethod::kExact)
      rays = exact_exit_rays(trace_refraction_paths(glass, eye, resolution, index_one, {})).rays;
    if (m == ExitMethod::kBackSearch)
      rays = back_search_exit_rays(*surface, *map, eye, resolution, 1.0).rays;
    if (m == ExitMethod::kWyman05)
      rays = wyman05_exit_rays(*surface, *map, eye, resolution, 1.0).rays;
    if (m == ExitMethod::kTirK)
      rays = tir_k_exit_rays(*surface, layers, eye, resolution, 1.0, 4).rays;
    ASSERT_GT(rays.rays.size(), 1500u) << exit_method_name(m);
    double off_line = 0, off_direction = 0;
    for (size_t i = 0; i < rays.rays.size(); ++i) {
      const Ray straight = eye_pixel_ray(*camera, rays.pixel[i]);
      const glm::dvec3 v = rays.rays[i].origin - straight.origin;
      off_line =
          std::max(off_line, glm::length(v - glm::dot(v, straight.direction) * straight.direction));
      off_direction =
          std::max(off_direction, glm::distance(rays.rays[i].direction, straight.direction));
    }
    EXPECT_LT(off_line, 1e-6) << exit_method_name(m);
    EXPECT_LT(off_direction, 1e-12) << exit_method_name(m);
  }
}

// The exact exit against the exact paths through a glass torus (rays re-enter it, some end by
// TIR): no error, to rounding, and full TIR agreement.
TEST(RefractionRays, TheExactExitAgreesWithItself) {
  Scene scene;
  scene.objects.push_back({"object", make_sphere(1.0, 96, 48)});
  const EmbreeTracer tracer(scene);
  const Reflector glass = make_reflector("torus", {2.2, 0, 0}, 0.8);
  Eye eye;
  eye.position = default_refraction_eye();
  eye.look_at = glass.center;
  eye.fov_y_deg = 16.0;
  SolidRefractionParams params;
  params.index = 2.4;
  const RefractionPaths paths =
      trace_refraction_paths(glass, eye, 64, params, [&](const Ray& r) { return tracer.trace(r); });
  const ExitRays exit = exact_exit_rays(paths);
  std::vector<Hit> hits(exit.rays.rays.size());
  tracer.trace(exit.rays.rays, hits);
  const ExitAgreement a = compare_exits(exit, hits, paths);
  ASSERT_GT(a.compared, 1000u);
  EXPECT_GT(a.tir_truth, 0u);
  EXPECT_EQ(a.tir_agree, a.glass_pixels);
  EXPECT_EQ(a.no_ray, 0u);
  EXPECT_EQ(a.hit_disagree, 0u);
  EXPECT_LT(a.exit_point_p99, 1e-6);  // float surface points
  EXPECT_LT(a.exit_dir_p99, 1e-12);
}

class RefractionExperiment : public testing::GpuTest {};

// Every exit method through a glass sphere: the exact exit agrees with the exact path, the back
// search within a few texels of its map, the single bend misses the exit by about the glass's
// thickness, and the stage ran once per method.
TEST_F(RefractionExperiment, RunRecordsEachExitMethodAgainstTheExactPath) {
  Descriptor d = refraction_descriptor("single");
  SweepAxis exits;
  exits.keys = {"scene.exit"};
  exits.where = {"test", 1};
  for (const char* e : {"single", "exact", "back_search"})
    exits.values.push_back({{std::string(e), {"test"}}});
  d.axes.push_back(exits);
  apply_override(d, "scene.object", std::string("procedural:sphere"), {"--set scene.object"});
  const Plan plan = make_plan(d);
  ASSERT_EQ(plan.points.size(), 3u);
  EXPECT_TRUE(plan.warnings.empty()) << plan.warnings.front();
  RunOptions options;
  options.results_root =
      std::filesystem::temp_directory_path() / ("occam_refraction_" + std::to_string(::getpid()));
  const RunSummary run = run_experiment(d, plan, options);
  ASSERT_EQ(run.failed, 0u);
  EXPECT_EQ(run.ran[StageId::kRefraction], 3u);
  for (const Point& p : plan.points) {
    std::ifstream in(store::point_dir(run.dir, p.id) / store::kMetricsFile);
    const nlohmann::json j = nlohmann::json::parse(in);
    const nlohmann::json& r = j.at("refraction");
    const std::string exit = p.text("scene.exit");
    EXPECT_GT(r["glass_pixels"].get<size_t>(), 500u);
    EXPECT_GT(r["compared"].get<size_t>(), 500u);
    EXPECT_GT(j["metrics"]["truth_hits"].get<size_t>(), 100u) << exit;
    EXPECT_EQ(r["tir_truth"], 0);  // a sphere entered from outside never reflects totally
    if (exit == "exact") {
      EXPECT_LT(r["exit_point_p99"].get<double>(), 1e-6);  // float surface points
      EXPECT_LT(r["exit_dir_rad_p99"].get<double>(), 1e-9);
      EXPECT_EQ(r["tir_agree"], r["glass_pixels"]);
      EXPECT_EQ(r["final_hit_disagree"], 0);
      EXPECT_LT(r["final_hit_p99"].get<double>(), 1e-4);
    } else if (exit == "back_search") {
      EXPECT_EQ(r["tir_agree"], r["glass_pixels"]);
      EXPECT_LT(r["exit_point_p99"].get<double>(), 0.03);  // texels of 1.6 / 256 bounding radii
      EXPECT_LT(r["no_ray"].get<double>(), 0.01 * r["glass_pixels"].get<double>());
    } else {
      EXPECT_GT(r["exit_point_p50"].get<double>(), 0.5);  // a chord of a sphere of radius 0.8
      EXPECT_GT(r["exit_dir_rad_p50"].get<double>(), 0.02);
    }
  }
  std::filesystem::remove_all(options.results_root);
}

}  // namespace
}  // namespace occam
