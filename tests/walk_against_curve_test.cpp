// hierarchical and dda against curve, ray by ray on the compare scene's reflected rays: the
// walks must find what curve's samples find.
#include <algorithm>
#include <optional>
#include <ostream>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "cameras/registry.h"
#include "impostor/placement.h"
#include "intersect/cpu_intersect.h"
#include "jobs/compare_job.h"
#include "support/impostor_fixture.h"
#include "support/report.h"
#include "support/test_cameras.h"

namespace occam {
namespace {

using testing::Fixture;

// hierarchical finds every hit curve finds, at the same t within refinement precision: on the
// pinhole, the orthographic camera and the graph camera (bent and merged across the object) by
// walking the pyramid along each projective piece's image line, on the SPOC (curved rays, ramp
// across the object) stretch by stretch through its stretch bound, and on the fisheye (no
// projective pieces, no stretch bound) by curve's own samples in groups. Where curve steps over a
// texel the ray passes just behind (a crossing curve never sees), the walk may stop there first:
// such a hit must be a real crossing, in front of the stored depth just before it and within the
// thickness behind it at it.
struct WalkCase {
  std::string name, camera;
  ParamSet params;
};

void PrintTo(const WalkCase& c, std::ostream* os) {
  *os << c.name;
}

// Every suite camera at its defaults, so a new camera is walked with no edit here; and the SPOC's
// bump profile with its ramp across the object, and its linear profile whose hole covers the
// pixels around the pole at every depth (the camera's own contract set): a stretch that jumps the
// hole has a box that cannot shrink.
std::vector<WalkCase> walk_cases() {
  std::vector<WalkCase> cases;
  for (const CameraEntry& e : testing::suite_cameras())
    cases.push_back({std::string(e.name), std::string(e.name), {}});
  ParamSet bump(SourceLocation{"test"});
  bump.set("profile", std::string("bump"));
  bump.set("displacement", 0.5);
  bump.set("ramp_start", -0.3);
  bump.set("ramp_end", 0.3);
  cases.push_back({"spoc_bump", "spoc", bump});
  for (NamedParams& s : find_camera("spoc").contract_parameter_sets())
    if (s.name == "linear_hole") cases.push_back({"spoc_linear_hole", "spoc", std::move(s.params)});
  return cases;
}

// The fisheye (a test camera: straight rays with curved images, neither projective pieces nor a
// stretch bound) is registered for the suite, so its impostor is captured as a plugin's would be.
class HierarchicalAgainstCurve : public ::testing::TestWithParam<WalkCase> {
 protected:
  static void SetUpTestSuite() { register_camera(camera_entry<FisheyeCamera>()); }
  static void TearDownTestSuite() { unregister_camera("fisheye"); }
};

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
  const WalkCase& c = GetParam();
  Fixture f(scene.objects[0].mesh, job.reflector.center, 256, c.camera, c.params);
  const SecondaryRays rays =
      make_secondary_rays(job.reflector, scene.eye, 96, SecondaryKind::kReflect);
  const IntersectParams params;
  std::vector<RayOutcome> curve(rays.rays.size()), hier(rays.rays.size());
  intersect_cpu(Method::kCurve, f.impostor.target(), params, rays.rays, curve);
  intersect_cpu(Method::kHierarchical, f.impostor.target(), params, rays.rays, hier);
  const bool walks = hierarchical_walk(f.impostor.camera_f().caps()) != device::kWalkGrouped;
  const float thickness = params.thickness * float(f.impostor.target().bounds.radius);
  size_t curve_hits = 0, same = 0, earlier = 0, hier_cells = 0, curve_cells = 0;
  size_t hier_steps = 0, curve_steps = 0, far_earlier = 0, hier_gave_up = 0, curve_gave_up = 0;
  for (size_t i = 0; i < curve.size(); ++i) {
    curve_cells += curve[i].cells;
    hier_cells += hier[i].cells;
    curve_steps += curve[i].steps;
    hier_steps += hier[i].steps;
    hier_gave_up += hier[i].reason == EndReason::kOutOfSteps;
    curve_gave_up += curve[i].reason == EndReason::kOutOfSteps;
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
    ASSERT_LT(hier[i].t, curve[i].t)
        << "ray " << i << ": a later hit than curve's, after " << hier[i].steps << " steps and "
        << hier[i].cells << " cells (curve: " << curve[i].steps << " steps)";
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
    // Curve steps over crossings where the ray passes a texel's depth by a hair (gaps of 1e-5),
    // and the walks see those in the last sliver of a texel too (may_cross_before_exit): measured
    // on the pinhole on 49 of 988 hits within one of curve's steps, 3 farther back; on the graph
    // camera 49 and 4 of 988; on the orthographic camera 44 and 4 of 966; on the SPOC, whose
    // stretch walk probes both ends of every texel near the surface, 106 and 15 of 974 (bump), 62
    // and 9 of 986 (linear hole). Each is checked above as a real crossing.
    const bool stretches =
        hierarchical_walk(f.impostor.camera_f().caps()) == device::kWalkStretches;
    EXPECT_LE(double(earlier), (stretches ? 0.14 : 0.07) * double(curve_hits));
    EXPECT_LE(double(far_earlier), (stretches ? 0.025 : 0.006) * double(curve_hits));
    // O(log N) work: at most 3 log2(256) cells per ray on average.
    EXPECT_LE(double(hier_cells) / double(curve.size()), 3.0 * 8.0);
  }
  // The walk never gives up where curve does not (a walk stuck at fine stretches would).
  EXPECT_LE(hier_gave_up, curve_gave_up);
  RecordProperty("curve_hits", std::to_string(curve_hits));
  RecordProperty("out_of_steps", fmt::format("{} (curve {})", hier_gave_up, curve_gave_up));
  RecordProperty("same_t", std::to_string(same));
  RecordProperty("earlier_crossing", std::to_string(earlier));
  RecordProperty("earlier_by_more_than_a_step", std::to_string(far_earlier));
  RecordProperty("cells_per_ray_hierarchical",
                 testing::sci(double(hier_cells) / double(curve.size())));
  RecordProperty("cells_per_ray_curve", testing::sci(double(curve_cells) / double(curve.size())));
}

INSTANTIATE_TEST_SUITE_P(Cameras, HierarchicalAgainstCurve, ::testing::ValuesIn(walk_cases()),
                         [](const auto& p) { return p.param.name; });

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
  if (f.impostor.camera_f().capture_passes() > 1) {
    EXPECT_GT(multi_span, 20u) << "rays should cross from frustum to frustum";
  }
  RecordProperty("only_dda", std::to_string(only_dda));
  RecordProperty("only_curve", std::to_string(only_curve));
  std::sort(diffs.begin(), diffs.end());
  EXPECT_LT(diffs[diffs.size() / 2], 0.01);  // bounding radii
  RecordProperty("hit_agreement", testing::sci(double(both) / double(either)));
  RecordProperty("median_position_diff", testing::sci(diffs[diffs.size() / 2]));
}

// Every suite camera dda runs on (perspective_dda): the pinhole, the orthographic and the graph
// camera, and a new one with no edit here.
std::vector<std::string> dda_cameras() {
  std::vector<std::string> names;
  const BoundingSphere unit{{0, 0, 0}, 1.0};
  for (const CameraEntry& e : testing::suite_cameras())
    if (make_camera<float>(e, place_camera(e, unit, {0.3, 0.35, 1.0}, 64))->caps().perspective_dda)
      names.emplace_back(e.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Cameras, DdaAgainstCurve, ::testing::ValuesIn(dda_cameras()));

// Rays that cross the linear SPOC's hole (the line from its centre of projection through the
// pole, where no pixel has a preimage): a stretch across it has an image box that cannot shrink,
// so the walk halves it down to its finest share. Past the hole the walk must still find every
// hit curve finds, and give up on no ray curve answers.
TEST(HierarchicalAcrossTheHole, FindsEveryHitCurveFinds) {
  CompareJob job;
  const Scene scene = compare_scene(job);
  const std::vector<WalkCase> cases = walk_cases();
  const auto found = std::find_if(cases.begin(), cases.end(),
                                  [](const auto& w) { return w.name == "spoc_linear_hole"; });
  ASSERT_NE(found, cases.end()) << "the SPOC's linear_hole set is gone";
  const WalkCase& c = *found;
  Fixture f(scene.objects[0].mesh, job.reflector.center, 256, c.camera, c.params);
  const BoundingSphere bounds = scene.bounding_sphere();
  const glm::dvec3 to_eye = glm::normalize(job.reflector.center - bounds.center);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Ray> rays;
  while (rays.size() < 8000) {
    const glm::dvec3 dir(u(rng), u(rng), u(rng));
    if (glm::length(dir) < 0.1 || glm::length(dir) > 1.0) continue;
    // Through a point within 1e-3 radii of the pole's line, inside the bounding sphere.
    const glm::dvec3 near_axis = bounds.center +
                                 (0.3 + 0.35 * (u(rng) + 1.0)) * bounds.radius * to_eye +
                                 1e-3 * bounds.radius * glm::dvec3(u(rng), u(rng), u(rng));
    rays.push_back({near_axis - 3.0 * bounds.radius * glm::normalize(dir), glm::normalize(dir)});
  }
  std::vector<RayOutcome> curve(rays.size()), hier(rays.size());
  intersect_cpu(Method::kCurve, f.impostor.target(), {}, rays, curve);
  intersect_cpu(Method::kHierarchical, f.impostor.target(), {}, rays, hier);
  size_t curve_hits = 0, hier_hits = 0, hier_gave_up = 0, curve_gave_up = 0;
  uint32_t most_steps = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    curve_hits += curve[i].hit();
    hier_hits += hier[i].hit();
    hier_gave_up += hier[i].reason == EndReason::kOutOfSteps;
    curve_gave_up += curve[i].reason == EndReason::kOutOfSteps;
    most_steps = std::max(most_steps, hier[i].steps);
    EXPECT_TRUE(!curve[i].hit() || hier[i].hit()) << "ray " << i;
  }
  EXPECT_GT(curve_hits, 1000u);
  EXPECT_LE(hier_gave_up, curve_gave_up);
  RecordProperty("hits", fmt::format("{} (curve {})", hier_hits, curve_hits));
  RecordProperty("most_steps", std::to_string(most_steps));
}

// Two squares facing the eye, the left one at depth 5 and the right one at depth 6: a ray that
// reaches the left square's depth 1/256 px before its image leaves the square's last texel crosses
// the impostor's surface there, in a sliver no probe of the walk lands in, and then passes in
// front of the right square's texels, which the walk skips whole. hierarchical must stop at that
// crossing; curve, whose samples are 1 px apart, steps over it.
TEST(HierarchicalOnADepthStep, FindsTheCrossingBeforeATexelsExit) {
  TriangleMesh step;
  step.positions = {{-1, -1, 0}, {0, -1, 0},  {0, 1, 0},  {-1, 1, 0},
                    {0, -1, -1}, {1, -1, -1}, {1, 1, -1}, {0, 1, -1}};
  step.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  Fixture f(std::move(step), {0.0, 0.0, 5.0}, 128);
  const Camera<double>& cam = f.impostor.camera_d();
  const ImpostorImage& image = f.impostor.image();
  const int row = image.height / 2;
  // The left square's last texel on the row, and its stored depth.
  int last = -1;
  for (int x = 0; x + 1 < image.width; ++x) {
    const size_t here = size_t(row) * size_t(image.width) + size_t(x);
    if (image.covered(here) && image.covered(here + 1) &&
        image.depth[here + 1] > image.depth[here] + 0.5f)
      last = x;
  }
  ASSERT_GE(last, 0) << "no depth step on the row";
  const size_t texel = size_t(row) * size_t(image.width) + size_t(last);
  const double stored = image.depth[texel], y = row + 0.5;
  const auto crossing = cam.unproject({last + 1 - 1.0 / 256, y}, stored);
  const auto from = cam.unproject({last - 2.0, y}, stored - 0.02);
  const auto to = cam.unproject({last + 4.0, y}, stored + 0.02);
  ASSERT_TRUE(crossing && from && to);
  const glm::dvec3 dir = glm::normalize(*to - *from);
  const Ray ray{*crossing - 2.0 * dir, dir};
  const RayOutcome hier = intersect_cpu(Method::kHierarchical, f.impostor.target(), {}, ray);
  const RayOutcome curve = intersect_cpu(Method::kCurve, f.impostor.target(), {}, ray);
  ASSERT_TRUE(hier.hit()) << end_reason_name(hier.reason);
  EXPECT_NEAR(hier.t, 2.0, 1e-3);
  EXPECT_EQ(hier.texel, uint32_t(texel));
  EXPECT_TRUE(!curve.hit() || curve.t > 2.01)
      << "curve should step over the sliver (else the case tests nothing)";
}

}  // namespace
}  // namespace occam
