// The intersection methods' analytic checks, and the CPU reference against its Vulkan twin.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "cameras/pinhole/pinhole.h"
#include "cameras/registry.h"
#include "groundtruth/embree_tracer.h"
#include "impostor/impostor.h"
#include "intersect/cpu_intersect.h"
#include "intersect/environment_map.h"
#include "intersect/gpu_intersect.h"
#include "jobs/compare_job.h"
#include "scene/procedural.h"
#include "support/gpu.h"
#include "support/impostor_fixture.h"
#include "support/ray_outcomes.h"
#include "support/report.h"

namespace occam {
namespace {

using testing::Fixture;

// The methods that search the impostor's depth (intersect_params.h's set, not a list of our own).
std::vector<Method> search_methods() {
  std::vector<Method> methods;
  for (Method m : kAllMethods)
    if (kSearchMethods & method_bit(m)) methods.push_back(m);
  return methods;
}

TEST(Intersect, RaysFromTheImpostorCentreFindWhatTheImpostorHolds) {
  // A convex object seen from the impostor's own centre of projection: every ray through a texel
  // centre must hit, within one texel footprint of the true point.
  Fixture f(make_sphere(1.0, 96, 48), {0.3, 0.2, 3.0}, 128);
  const auto& pin = dynamic_cast<const PinholeCamera<double>&>(f.impostor.camera_d());
  std::vector<Ray> rays;
  std::vector<size_t> texels;
  for (size_t t = 0; t < f.impostor.image().size(); ++t) {
    if (!f.impostor.image().covered(t)) continue;
    const glm::dvec2 pixel(double(t % 128) + 0.5, double(t / 128) + 0.5);
    rays.push_back(
        {pin.frame().eye, glm::normalize(f.impostor.camera_d().ray(pixel).segments[0].per_depth)});
    texels.push_back(t);
  }
  ASSERT_GT(rays.size(), 2000u);
  IntersectParams params;
  params.refine_steps = 16;
  for (Method m : search_methods()) {
    std::vector<RayOutcome> out(rays.size());
    intersect_cpu(m, f.impostor.target(), params, rays, out);
    size_t hits = 0;
    double worst_in_footprints = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
      const Hit truth = f.tracer->trace(rays[i]);
      ASSERT_TRUE(truth.hit());
      if (!out[i].hit()) continue;
      ++hits;
      const glm::dvec3 x = rays[i].origin + truth.t * rays[i].direction;
      const double depth = pin.frame().to_view(x).z;
      const double footprint = depth / pin.fx();  // one texel's width at that depth
      worst_in_footprints =
          std::max(worst_in_footprints, glm::distance(glm::dvec3(out[i].position), x) / footprint);
    }
    EXPECT_EQ(hits, rays.size()) << method_name(m);
    EXPECT_LE(worst_in_footprints, 1.0) << method_name(m);
    RecordProperty(std::string(method_name(m)) + "_worst_footprints",
                   testing::sci(worst_in_footprints));
  }
}

// The search clips rays to the object's bounding sphere only to save steps: starting the march
// there must find what a march from well outside it finds. Every mesh touches its bounding sphere
// at its extreme vertex; the sphere and the cube's corners touch it over much of their surface.
TEST(Intersect, StartingAtTheBoundingSphereLosesNoHit) {
  for (const char* object : {"procedural:sphere", "procedural:cube", "assimp:PLY/Wuson.ply"}) {
    CompareJob job;
    job.mesh = object;
    const Scene scene = compare_scene(job);
    Fixture f(scene.objects[0].mesh, job.reflector.center, 256);
    ImpostorTarget padded = f.impostor.target();
    padded.bounds.radius *= 1.3;  // as if two specks stood outside the object
    const SecondaryRays rays =
        make_secondary_rays(job.reflector, scene.eye, 96, SecondaryKind::kReflect);
    // curve and hierarchical step by the ray's image speed, so the start alone differs (dda and
    // linear_binary divide the clipped span, which the padding lengthens).
    for (Method m : {Method::kCurve, Method::kHierarchical}) {
      std::vector<RayOutcome> tight(rays.rays.size()), loose(rays.rays.size());
      intersect_cpu(m, f.impostor.target(), {}, rays.rays, tight);
      intersect_cpu(m, padded, {}, rays.rays, loose);
      const auto hits = [](const std::vector<RayOutcome>& v) {
        return double(
            std::count_if(v.begin(), v.end(), [](const RayOutcome& o) { return o.hit(); }));
      };
      ASSERT_GT(hits(loose), 500.0) << method_name(m) << " on " << object;
      // Before the march accepted a start behind the surface, 20% were lost on the sphere; a
      // march's samples fall elsewhere from another start, which moves 0.9% on Wuson.
      EXPECT_GE(hits(tight), 0.99 * hits(loose)) << method_name(m) << " on " << object;
      RecordProperty(std::string(method_name(m)) + "_" + object,
                     fmt::format("{} of {}", hits(tight), hits(loose)));
    }
  }
}

// dda needs both ends of a span projected; a span that starts before the camera's near depth or
// ends past its far one (bounds wider than the depth range the camera was placed for) is cut to
// the domain's edges instead of being dropped.
TEST(Intersect, DdaSearchesSpansThatStartOutsideTheDomain) {
  CompareJob job;
  job.mesh = "procedural:sphere";
  const Scene scene = compare_scene(job);
  Fixture f(scene.objects[0].mesh, job.reflector.center, 256);
  ImpostorTarget padded = f.impostor.target();
  padded.bounds.radius *= 1.3;  // the march now starts in front of near for most rays
  const SecondaryRays rays =
      make_secondary_rays(job.reflector, scene.eye, 96, SecondaryKind::kReflect);
  IntersectParams params;
  params.max_steps = 1 << 16;  // spans from near the near plane image far outside the picture
  std::vector<RayOutcome> tight(rays.rays.size()), loose(rays.rays.size());
  intersect_cpu(Method::kDda, f.impostor.target(), params, rays.rays, tight);
  intersect_cpu(Method::kDda, padded, params, rays.rays, loose);
  const auto hits = [](const std::vector<RayOutcome>& v) {
    return double(std::count_if(v.begin(), v.end(), [](const RayOutcome& o) { return o.hit(); }));
  };
  ASSERT_GT(hits(tight), 500.0);
  EXPECT_GE(hits(loose), 0.99 * hits(tight));
}

TEST(Intersect, BillboardReproducesTheRayQuadIntersection) {
  // A planar textured object lying in the billboard's own plane: the billboard is then exact.
  TriangleMesh quad = make_plane(1.6, 8);
  quad.transform(make_transform({0, 0, 0}, {1, 0, 0}, 90.0, 1.0));  // y-up plane to facing +z
  Fixture f(std::move(quad), {0.0, 0.0, 3.0}, 128);
  std::mt19937 rng(12111);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  size_t hits = 0, truth_hits = 0;
  double worst = 0;
  for (int i = 0; i < 5000; ++i) {
    const glm::dvec3 origin(2.0 * u(rng), 2.0 * u(rng), 2.5 + u(rng));
    const glm::dvec3 target(0.75 * u(rng), 0.75 * u(rng), 0.0);
    const Ray ray{origin, glm::normalize(target - origin)};
    const Hit truth = f.tracer->trace(ray);
    const RayOutcome o = intersect_cpu(Method::kBillboard, f.impostor.target(), {}, ray);
    truth_hits += truth.hit();
    if (!truth.hit() || !o.hit()) continue;
    ++hits;
    // The seed's ray-quad answer: the ray's point in the plane z = 0.
    const glm::dvec3 analytic = origin + (-origin.z / ray.direction.z) * ray.direction;
    worst = std::max(worst, glm::distance(glm::dvec3(o.position), analytic));
  }
  EXPECT_EQ(truth_hits, 5000u);
  EXPECT_EQ(hits, truth_hits);
  EXPECT_LT(worst, 1e-5);
}

TEST(Intersect, DdaIsDeclaredForPerspectiveCamerasOnly) {
  std::string why;
  EXPECT_TRUE(method_supports(Method::kDda, make_camera<float>("pinhole", {})->caps()));
  EXPECT_TRUE(method_supports(Method::kDda, make_camera<float>("orthographic", {})->caps()));
  EXPECT_FALSE(method_supports(Method::kDda, make_camera<float>("spoc", {})->caps(), &why));
  EXPECT_NE(why.find("perspective_dda"), std::string::npos);
  EXPECT_THROW(parse_method("lienar_binary", SourceLocation{"test"}), Error);
}

TEST(Intersect, EndReasonsSayWhyARayStopped) {
  Fixture f(make_sphere(1.0, 32, 16), {0.0, 0.0, 3.0}, 64);
  const Ray away{{0, 0, 2}, {0, 0, 1}};      // leaves the bounds without meeting them again
  const Ray aside{{5, 5, 5}, {1, 0, 0}};     // never meets the bounding sphere
  const Ray through{{0, 0, 2}, {0, 0, -1}};  // hits
  for (Method m : search_methods()) {
    EXPECT_EQ(intersect_cpu(m, f.impostor.target(), {}, aside).reason, EndReason::kMissedBounds)
        << method_name(m);
    EXPECT_NE(intersect_cpu(m, f.impostor.target(), {}, away).reason, EndReason::kHit)
        << method_name(m);
    EXPECT_EQ(intersect_cpu(m, f.impostor.target(), {}, through).reason, EndReason::kHit)
        << method_name(m);
    if (m == Method::kLinearBinary) continue;  // its step count is fixed up front, never exhausted
    IntersectParams starved;
    starved.max_steps = 1;
    const Ray across{{-3.0, 0.2, 0.0}, {1, 0, 0}};  // its image crosses the impostor: many steps
    EXPECT_EQ(intersect_cpu(m, f.impostor.target(), starved, across).reason, EndReason::kOutOfSteps)
        << method_name(m);
  }
}

class IntersectGpu : public testing::GpuTest {};

// The CPU search and its Vulkan twin answer every ray alike: the same hit or miss, and hit points
// within 1e-3 bounding radii (float rounding on either side moves a refined crossing by a small
// part of one step; measured at most 1.5e-4, the SPOC's curve).
void expect_twins_agree(const CompareResult& r) {
  for (const TwinAgreement& t : r.twins) {
    EXPECT_EQ(t.hit_disagreements, 0u) << t.method << ": rays with a hit on one side only";
    EXPECT_LT(t.max_position_diff, 1e-3) << t.method;
    ::testing::Test::RecordProperty(t.method + "_max_position_diff",
                                    testing::sci(t.max_position_diff));
  }
}

CompareResult compare_twins(const vk::Context& context, CompareJob job, const std::string& tag) {
  job.out_dir = std::filesystem::temp_directory_path() /
                ("occam_" + tag + "_twins_" + std::to_string(::getpid()));
  const CompareResult r = run_compare_job(context, job);
  std::filesystem::remove_all(job.out_dir);
  return r;
}

TEST_F(IntersectGpu, EnvmapParallaxErrorGrowsAsTheObjectComesNear) {
  // Rays start 0.3 off the cube map's centre, as from a reflector's surface; the error is the
  // angle between the looked-up point and the true one, seen from the ray's origin.
  std::vector<double> errors;
  for (double distance : {1.5, 3.0, 6.0}) {
    Scene scene;
    TriangleMesh ball = make_sphere(0.5, 48, 24);
    ball.transform(make_transform({distance, 0, 0}, {0, 1, 0}, 0.0, 1.0));
    scene.objects.push_back({"ball", std::move(ball)});
    const EmbreeTracer tracer(scene);
    const EnvironmentMap map(context(), scene, {0, 0, 0}, 128, 100.0);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.45, 0.45);
    double sum = 0;
    int n = 0;
    for (int i = 0; i < 2000; ++i) {
      const glm::dvec3 origin(0, 0.3, 0);
      const Ray ray{origin, glm::normalize(glm::dvec3(distance, u(rng), u(rng)) - origin)};
      const Hit truth = tracer.trace(ray);
      const RayOutcome o = map.lookup(ray);
      if (!truth.hit() || !o.hit()) continue;
      sum += std::acos(std::clamp(
          glm::dot(glm::normalize(glm::dvec3(o.position) - origin), ray.direction), -1.0, 1.0));
      ++n;
    }
    ASSERT_GT(n, 500);
    errors.push_back(sum / n);
  }
  EXPECT_GT(errors[0], errors[1]);
  EXPECT_GT(errors[1], errors[2]);
  EXPECT_GT(errors[0], 2.0 * errors[2]);
  RecordProperty(
      "angle_error_rad_at_1_5_3_6",
      testing::sci(errors[0]) + " " + testing::sci(errors[1]) + " " + testing::sci(errors[2]));
}

// The graph camera's twins, on every method but envmap (which has no impostor camera).
TEST_F(IntersectGpu, CpuAndVulkanTwinsAgreeOnTheGraphCamera) {
  CompareJob job;
  job.eye_resolution = 96;
  job.camera = "graph";
  job.methods = {Method::kBillboard, Method::kLinearBinary, Method::kDda, Method::kCurve,
                 Method::kHierarchical};
  const CompareResult r = compare_twins(context(), job, "graph");
  ASSERT_EQ(r.twins.size(), job.methods.size());
  expect_twins_agree(r);
  for (const MethodMetrics& m : r.gpu)
    if (m.method == "curve") {
      EXPECT_GT(m.coverage, 0.9);
    }
}

// On an object that touches its bounding sphere (a sphere, a cube's corners) the march starts on
// the surface, where a texel's one depth can lie in front of the entry point: the marching
// methods must still find what dda finds, on the CPU and on Vulkan.
TEST_F(IntersectGpu, MarchesFindSurfacesOnTheBoundingSphere) {
  const std::pair<const char*, int> cases[] = {{"procedural:sphere", 128},
                                               {"procedural:sphere", 256},
                                               {"procedural:sphere", 512},
                                               {"procedural:cube", 256}};
  for (const auto& [mesh, resolution] : cases) {
    CompareJob job;
    job.mesh = mesh;
    job.impostor_resolution = resolution;
    job.eye_resolution = 96;
    job.methods = {Method::kDda, Method::kLinearBinary, Method::kCurve, Method::kHierarchical};
    job.out_dir = std::filesystem::temp_directory_path() /
                  ("occam_bounding_sphere_" + std::to_string(::getpid()));
    const CompareResult r = run_compare_job(context(), job);
    std::filesystem::remove_all(job.out_dir);
    ASSERT_GT(r.truth_hits, 500u) << mesh;
    for (const auto* device : {&r.gpu, &r.cpu}) {
      ASSERT_EQ(device->size(), 4u);
      const double dda = device->front().coverage;
      EXPECT_GT(dda, 0.9) << mesh << " " << resolution;
      for (const MethodMetrics& m : *device) {
        EXPECT_GE(m.coverage, dda - 0.005) << m.method << " on " << mesh << " at " << resolution;
        RecordProperty(std::string(mesh).substr(std::string(mesh).find(':') + 1) + "_" +
                           std::to_string(resolution) + "_" + m.method,
                       testing::sci(m.coverage));
      }
    }
  }
}

// Outcomes compare field by field, and a failure shows each field.
TEST(RayOutcome, EqualOnlyInEveryField) {
  RayOutcome a;
  a.t = 1.5f;
  a.position = {0.25f, -1.0f, 2.0f};
  a.texel = 7;
  a.reason = EndReason::kHit;
  a.steps = 3;
  a.cells = 9;
  EXPECT_EQ(a, a);
  const auto changed = [&](auto change) {
    RayOutcome b = a;
    change(b);
    return b;
  };
  EXPECT_NE(changed([](RayOutcome& b) { b.t = std::nextafter(b.t, 2.0f); }), a);
  EXPECT_NE(changed([](RayOutcome& b) { b.position.y = -0.5f; }), a);
  EXPECT_NE(changed([](RayOutcome& b) { b.texel = 8; }), a);
  EXPECT_NE(changed([](RayOutcome& b) { b.reason = EndReason::kRejected; }), a);
  EXPECT_NE(changed([](RayOutcome& b) { b.steps = 4; }), a);
  EXPECT_NE(changed([](RayOutcome& b) { b.cells = 10; }), a);
  EXPECT_EQ(::testing::PrintToString(a),
            "{reason hit, t 1.5, position (0.25, -1, 2), texel 7, steps 3, cells 9}");
  const std::vector<RayOutcome> run = {a, a},
                                other = {a, changed([](RayOutcome&b) { b.steps = 4; })};
  EXPECT_EQ(testing::first_difference(run, run), "");
  EXPECT_EQ(testing::first_difference(run, other),
            "ray 1: {reason hit, t 1.5, position (0.25, -1, 2), texel 7, steps 3, cells 9} "
            "against {reason hit, t 1.5, position (0.25, -1, 2), texel 7, steps 4, cells 9}");
}

// GpuIntersector builds each method's pipeline on the method's first run and keeps its buffers
// from run to run: the methods run again in the other order, on a smaller batch, answer exactly as
// their first runs did, and each hits where the CPU reference does.
TEST_F(IntersectGpu, EachMethodRunsItsOwnPipeline) {
  Fixture f(make_sphere(1.0, 64, 32), {0.3, 0.2, 3.0}, 128);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::vector<Ray> rays;
  for (int i = 0; i < 4000; ++i) {
    const glm::dvec3 origin(2.5, 0.5, 2.0);
    rays.push_back({origin, glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)) - origin)});
  }
  const std::vector<Method> methods = {Method::kBillboard, Method::kLinearBinary, Method::kDda,
                                       Method::kCurve, Method::kHierarchical};
  GpuIntersector gpu(context(), f.impostor.target());
  std::vector<std::vector<RayOutcome>> first;
  for (Method m : methods) {
    std::vector<RayOutcome> out(rays.size()), cpu(rays.size());
    gpu.run(m, {}, rays, out);
    intersect_cpu(m, f.impostor.target(), {}, rays, cpu);
    size_t hits = 0, disagreements = 0;
    for (size_t i = 0; i < rays.size(); ++i) {
      hits += out[i].hit();
      disagreements += out[i].hit() != cpu[i].hit();
    }
    EXPECT_GT(hits, rays.size() / 4) << method_name(m);
    EXPECT_EQ(disagreements, 0u) << method_name(m);
    first.push_back(std::move(out));
  }
  // Billboard answers unlike the marches: a run on another method's pipeline would show.
  EXPECT_NE(testing::first_difference(first[0], first[4]), "");
  const std::span<const Ray> half = std::span<const Ray>(rays).first(rays.size() / 2);
  for (size_t k = methods.size(); k-- > 0;) {
    std::vector<RayOutcome> again(half.size());
    gpu.run(methods[k], {}, half, again);
    EXPECT_EQ(testing::first_difference(again, std::span(first[k]).first(half.size())), "")
        << method_name(methods[k]);
  }
}

TEST_F(IntersectGpu, CpuAndVulkanTwinsAgree) {
  CompareJob job;
  job.eye_resolution = 128;
  const CompareResult r = compare_twins(context(), job, "pinhole");
  ASSERT_EQ(r.twins.size(), compare_methods().size());
  expect_twins_agree(r);
  // The pinhole impostor misses part of what the reflector sees around the silhouette.
  for (const MethodMetrics& m : r.gpu)
    if (m.method == "curve") {
      EXPECT_LT(m.coverage, 1.0);
      EXPECT_GT(m.coverage, 0.9);
      EXPECT_LT(m.band_coverage, m.coverage);
    }
}

// The cameras beside the pinhole, each method each runs but envmap (which has no impostor
// camera), and the SPOC's bump profile beside its linear default.
TEST_F(IntersectGpu, CpuAndVulkanTwinsAgreeOnTheSpocAndOrthographicCameras) {
  ParamSet bump(SourceLocation{"intersect_test"});
  bump.set("profile", std::string("bump"));
  bump.set("displacement", 0.5);
  bump.set("falloff_radius", 3.0);
  const std::tuple<std::string, std::string, ParamSet> cases[] = {
      {"spoc", "spoc", {}}, {"spoc_bump", "spoc", bump}, {"orthographic", "orthographic", {}}};
  for (const auto& [tag, camera, params] : cases) {
    SCOPED_TRACE(tag);
    CompareJob job;
    job.eye_resolution = 96;
    job.camera = camera;
    job.camera_params = params;
    job.methods = {Method::kBillboard, Method::kLinearBinary, Method::kCurve,
                   Method::kHierarchical};
    if (method_supports(Method::kDda, make_camera<float>(camera, params)->caps()))
      job.methods.push_back(Method::kDda);  // the orthographic camera: one piece, w = 1
    const CompareResult r = compare_twins(context(), job, tag);
    ASSERT_EQ(r.twins.size(), job.methods.size());
    expect_twins_agree(r);
    // Agreement on misses alone would say little: the marches hit most rays.
    for (const MethodMetrics& m : r.gpu)
      if (m.method != "billboard") {
        EXPECT_GT(m.coverage, 0.5) << m.method;
      }
  }
}

}  // namespace
}  // namespace occam
