// The intersection methods' analytic checks, and the CPU reference against its Vulkan twin.
#include <algorithm>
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
#include "jobs/compare_job.h"
#include "scene/procedural.h"
#include "support/gpu.h"
#include "support/report.h"

namespace occam {
namespace {

Scene one_object(TriangleMesh mesh) {
  Scene scene;
  scene.objects.push_back({"object", std::move(mesh)});
  return scene;
}

ImpostorDescription exact_description(const std::string& camera, const Scene& scene,
                                      const glm::dvec3& eye, int resolution,
                                      const ParamSet& overrides) {
  ImpostorDescription d(camera, scene.bounding_sphere(), ImpostorPlacement::at(eye), resolution,
                        CapturePath::kExact);
  d.camera_params = overrides;
  return d;
}

// A scene of one mesh and its exact impostor from `eye`.
struct Fixture {
  Scene scene;
  std::unique_ptr<EmbreeTracer> tracer;
  Impostor impostor;

  Fixture(TriangleMesh mesh, const glm::dvec3& eye, int resolution,
          const std::string& camera = "pinhole", const ParamSet& overrides = {})
      : scene(one_object(std::move(mesh))),
        tracer(std::make_unique<EmbreeTracer>(scene)),
        impostor(capture_impostor(exact_description(camera, scene, eye, resolution, overrides),
                                  scene, {.tracer = tracer.get()})) {}
};

constexpr Method kSearchMethods[] = {Method::kLinearBinary, Method::kDda, Method::kCurve,
                                     Method::kHierarchical};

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
  for (Method m : kSearchMethods) {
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
  EXPECT_FALSE(method_supports(Method::kDda, make_camera<float>("orthographic", {})->caps(), &why));
  EXPECT_NE(why.find("perspective_dda"), std::string::npos);
  EXPECT_THROW(parse_method("lienar_binary", SourceLocation{"test"}), Error);
}

TEST(Intersect, EndReasonsSayWhyARayStopped) {
  Fixture f(make_sphere(1.0, 32, 16), {0.0, 0.0, 3.0}, 64);
  const Ray away{{0, 0, 2}, {0, 0, 1}};      // leaves the bounds without meeting them again
  const Ray aside{{5, 5, 5}, {1, 0, 0}};     // never meets the bounding sphere
  const Ray through{{0, 0, 2}, {0, 0, -1}};  // hits
  for (Method m : kSearchMethods) {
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

// hierarchical finds every hit curve finds, at the same t within refinement precision: on the
// pinhole and the graph camera (bent and merged across the object) by walking the pyramid along
// each projective piece's image line, on the SPOC (curved rays, ramp across the object) stretch
// by stretch through its stretch bound, and on the orthographic camera (no projective pieces,
// no stretch bound) by curve's own samples in groups. Where curve steps over a texel the ray passes
// just behind (a crossing curve never sees), the walk may stop there first: such a hit must be a
// real crossing, in front of the stored depth just before it and within the thickness behind it at
// it.
class HierarchicalAgainstCurve : public ::testing::TestWithParam<std::string> {};

// The ray's gap (ray depth - stored depth) at x, or nothing off the impostor or on an empty texel.
std::optional<double> gap_at(const Fixture& f, const glm::vec3& x) {
  const auto p = f.impostor.camera_f().project(x);
  if (!p) return std::nullopt;
  const int px = int(std::floor(p->pixel.x)), py = int(std::floor(p->pixel.y));
  if (px < 0 || py < 0 || px >= f.impostor.image().width || py >= f.impostor.image().height)
    return std::nullopt;
  const size_t texel = size_t(py) * size_t(f.impostor.image().width) + size_t(px);
  if (!f.impostor.image().covered(texel)) return std::nullopt;
  return double(p->depth) - double(f.impostor.image().depth[texel]);
}

TEST_P(HierarchicalAgainstCurve, FindsEveryHitCurveFinds) {
  CompareJob job;
  const Scene scene = compare_scene(job);
  ParamSet spoc(SourceLocation{"test"});
  if (GetParam() == "spoc") {
    spoc.set("profile", std::string("bump"));
    spoc.set("displacement", 0.5);
    spoc.set("ramp_start", -0.3);
    spoc.set("ramp_end", 0.3);
  }
  Fixture f(scene.objects[0].mesh, job.reflector.center, 256, GetParam(), spoc);
  const SecondaryRays rays =
      make_secondary_rays(job.reflector, scene.eye, 96, SecondaryKind::kReflect);
  const IntersectParams params;
  std::vector<RayOutcome> curve(rays.rays.size()), hier(rays.rays.size());
  intersect_cpu(Method::kCurve, f.impostor.target(), params, rays.rays, curve);
  intersect_cpu(Method::kHierarchical, f.impostor.target(), params, rays.rays, hier);
  const bool walks = hierarchical_walk(f.impostor.camera_f().caps()) != device::kWalkGrouped;
  const float thickness = params.thickness * float(f.impostor.target().bounds.radius);
  size_t curve_hits = 0, same = 0, earlier = 0, hier_cells = 0, curve_cells = 0;
  size_t hier_steps = 0, curve_steps = 0, far_earlier = 0;
  for (size_t i = 0; i < curve.size(); ++i) {
    curve_cells += curve[i].cells;
    hier_cells += hier[i].cells;
    curve_steps += curve[i].steps;
    hier_steps += hier[i].steps;
    if (!curve[i].hit()) continue;
    ++curve_hits;
    ASSERT_TRUE(hier[i].hit()) << "ray " << i;
    if (!walks) {  // the grouped march probes curve's own samples
      EXPECT_EQ(hier[i].t, curve[i].t) << "ray " << i;
      continue;
    }
    // Curve's refined crossing lies within one step (1 px of image) over 2^refine_steps of the
    // true one, and so does the walk's, whose brackets are at most a texel long.
    const glm::vec3 o(rays.rays[i].origin), d(rays.rays[i].direction);
    const auto speed = f.impostor.camera_f().ray_speed(o + curve[i].t * d, d);
    ASSERT_TRUE(speed && *speed > 0) << "ray " << i;
    const float tolerance = 2.0f * params.stride_px / *speed / float(1 << params.refine_steps);
    if (std::abs(hier[i].t - curve[i].t) <= tolerance) {
      ++same;
      continue;
    }
    ASSERT_LT(hier[i].t, curve[i].t) << "ray " << i << ": a later hit than curve's";
    ++earlier;
    far_earlier += curve[i].t - hier[i].t > params.stride_px / *speed;
    const auto before = gap_at(f, o + (hier[i].t - tolerance) * d);
    const auto at = gap_at(f, o + hier[i].t * d);
    EXPECT_TRUE(!before || *before < 0) << "ray " << i;
    ASSERT_TRUE(at.has_value()) << "ray " << i;
    EXPECT_GE(*at, -1e-4 * thickness) << "ray " << i;
    EXPECT_LE(*at, thickness) << "ray " << i;
  }
  EXPECT_GT(curve_hits, 200u);
  // The grouped march reads the pyramid instead of texels, in fewer steps than curve (not fewer
  // reads); the walk reads fewer cells than curve reads texels.
  if (!walks) {
    EXPECT_LT(hier_steps, curve_steps) << "groups should save steps";
  } else {
    EXPECT_LT(hier_cells, curve_cells) << "the walk should read fewer cells than curve texels";
    // Curve steps over crossings where the ray passes a texel's depth by a hair (gaps of 1e-5):
    // measured on the pinhole on 37 of 988 hits within one of its steps, on 3 farther back; on
    // the SPOC, whose stretch walk probes both ends of every texel near the surface, on 91 of
    // 974 and 14 farther back (each checked above as a real crossing).
    const bool stretches =
        hierarchical_walk(f.impostor.camera_f().caps()) == device::kWalkStretches;
    EXPECT_LE(double(earlier), (stretches ? 0.12 : 0.05) * double(curve_hits));
    EXPECT_LE(double(far_earlier), (stretches ? 0.02 : 0.005) * double(curve_hits));
    // O(log N) work: at most 3 log2(256) cells per ray on average.
    EXPECT_LE(double(hier_cells) / double(curve.size()), 3.0 * 8.0);
  }
  RecordProperty("curve_hits", std::to_string(curve_hits));
  RecordProperty("same_t", std::to_string(same));
  RecordProperty("earlier_crossing", std::to_string(earlier));
  RecordProperty("earlier_by_more_than_a_step", std::to_string(far_earlier));
  RecordProperty("cells_per_ray_hierarchical",
                 testing::sci(double(hier_cells) / double(curve.size())));
  RecordProperty("cells_per_ray_curve", testing::sci(double(curve_cells) / double(curve.size())));
}

INSTANTIATE_TEST_SUITE_P(Cameras, HierarchicalAgainstCurve,
                         ::testing::Values("pinhole", "spoc", "graph", "orthographic"));

// dda runs frustum by frustum on the graph camera (each stretch of a ray inside one frustum is a
// line in the image) and must answer what curve answers, as it does on the pinhole.
class DdaAgainstCurve : public ::testing::TestWithParam<std::string> {};

TEST_P(DdaAgainstCurve, AnswersWhatCurveAnswers) {
  CompareJob job;
  const Scene scene = compare_scene(job);
  Fixture f(scene.objects[0].mesh, job.reflector.center, 256, GetParam());
  ASSERT_TRUE(method_supports(Method::kDda, f.impostor.camera_f().caps()));
  const SecondaryRays rays =
      make_secondary_rays(job.reflector, scene.eye, 96, SecondaryKind::kReflect);
  std::vector<RayOutcome> curve(rays.rays.size()), dda(rays.rays.size());
  intersect_cpu(Method::kCurve, f.impostor.target(), {}, rays.rays, curve);
  intersect_cpu(Method::kDda, f.impostor.target(), {}, rays.rays, dda);
  size_t both = 0, either = 0, multi_span = 0, only_dda = 0, only_curve = 0;
  std::vector<double> diffs;
  for (size_t i = 0; i < rays.rays.size(); ++i) {
    either += curve[i].hit() || dda[i].hit();
    only_dda += dda[i].hit() && !curve[i].hit();
    only_curve += curve[i].hit() && !dda[i].hit();
    if (curve[i].hit() && dda[i].hit()) {
      ++both;
      diffs.push_back(glm::length(curve[i].position - dda[i].position));
      std::array<ProjectiveSpan<float>, Camera<float>::kMaxProjectiveSpans> spans;
      const Ray& r = rays.rays[i];
      multi_span += f.impostor.camera_f().projective_spans(
                        glm::vec3(r.origin), glm::vec3(r.direction), 0.0f, 10.0f, spans) > 1;
    }
  }
  ASSERT_GT(either, 200u);
  // The methods part at silhouettes, where one steps into a texel the other bisects past: 96.9%
  // agree on the pinhole and 97.1% on the graph camera.
  EXPECT_GT(double(both) / double(either), 0.96);
  if (GetParam() == "graph") {
    EXPECT_GT(multi_span, 20u) << "rays should cross from frustum to frustum";
  }
  RecordProperty("only_dda", std::to_string(only_dda));
  RecordProperty("only_curve", std::to_string(only_curve));
  std::sort(diffs.begin(), diffs.end());
  EXPECT_LT(diffs[diffs.size() / 2], 0.01);  // bounding radii
  RecordProperty("hit_agreement", testing::sci(double(both) / double(either)));
  RecordProperty("median_position_diff", testing::sci(diffs[diffs.size() / 2]));
}

INSTANTIATE_TEST_SUITE_P(Cameras, DdaAgainstCurve, ::testing::Values("pinhole", "graph"));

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

TEST_F(IntersectGpu, CpuAndVulkanTwinsAgree) {
  CompareJob job;
  job.eye_resolution = 128;
  const CompareResult r = compare_twins(context(), job, "pinhole");
  ASSERT_EQ(r.twins.size(), kAllMethods.size());
  expect_twins_agree(r);
  // The pinhole impostor misses part of what the reflector sees around the silhouette.
  for (const MethodMetrics& m : r.gpu)
    if (m.method == "curve") {
      EXPECT_LT(m.coverage, 1.0);
      EXPECT_GT(m.coverage, 0.9);
      EXPECT_LT(m.band_coverage, m.coverage);
    }
}

// The cameras without dda, each method but envmap (which has no impostor camera), and the SPOC's
// bump profile beside its linear default.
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
