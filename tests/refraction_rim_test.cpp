// The glass's rim and its closed form: the refraction experiments see the whole glass, every
// exact path carries its impact parameter and the agreement is split by impact band; a glass
// torus with metrics.truth = "analytic" is traced as the smooth torus, not its 96 x 32 mesh.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "experiment/plan/plan.h"
#include "experiment/plan/point_glass.h"
#include "experiment/plan/point_rays.h"
#include "experiment/spec/descriptor.h"
#include "groundtruth/analytic_tracer.h"
#include "reflect/reflector_setup.h"
#include "refract/glass_face_map.h"
#include "refract/refraction_rays.h"
#include "refract/wyman05_exit.h"

namespace occam {
namespace {

constexpr double kRimFov = 50.0;  // the refraction experiments' framing

Eye rim_eye(const Reflector& glass) {
  Eye eye;
  eye.position = default_refraction_eye();
  eye.look_at = glass.center;
  eye.fov_y_deg = kRimFov;
  return eye;
}

// The angle between two unit directions, well conditioned near 0.
double angle(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// A sphere's impact parameter is the sine of the eye ray's incidence at the entry.
TEST(RefractionRim, ASpheresImpactParameterIsTheSineOfItsIncidence) {
  const Reflector glass = make_reflector("sphere", {2.2, 0, 0}, 0.8);
  const Eye eye = rim_eye(glass);
  const RefractionPaths paths = trace_refraction_paths(glass, eye, 48, {}, {});
  ASSERT_EQ(paths.impact.size(), paths.paths.size());
  ASSERT_GT(paths.paths.size(), 300u);
  const auto camera = eye_camera(eye, 48);
  for (size_t k = 0; k < paths.paths.size(); ++k) {
    const glm::dvec3 d = eye_pixel_ray(*camera, paths.pixel[k]).direction;
    const glm::dvec3 n = (paths.paths[k].entry_point - glass.center) / glass.radius;
    EXPECT_NEAR(paths.impact[k], glm::length(glm::cross(d, n)), 1e-9) << k;
  }
}

// With the rim in view the bands reach above 0.95; the exact path through a sphere never
// reflects totally in any band, and wyman05's TIR is reported band by band (most at the rim).
TEST(RefractionRim, FramedSphereReachesTheRimAndReportsTirByBand) {
  const Reflector glass = make_reflector("sphere", {2.2, 0, 0}, 0.8);
  const Eye eye = rim_eye(glass);
  const int resolution = 96;
  SolidRefractionParams params;
  params.index = 1.5;
  const RefractionPaths exact = trace_refraction_paths(glass, eye, resolution, params, {});
  EXPECT_EQ(exact.truth, "analytic sphere");
  const auto agreement = [&](const ExitRays& rays) {
    return compare_exits(rays, std::vector<Hit>(rays.rays.rays.size()), exact);
  };
  const ExitAgreement self = agreement(exact_exit_rays(exact));
  EXPECT_GT(self.impact_max, 0.99);
  ASSERT_EQ(self.bands.size(), std::size(kImpactBandEdges) - 1);
  EXPECT_EQ(self.bands.back().lo, 0.95);
  EXPECT_GT(self.bands.back().glass_pixels, 100u);
  size_t pixels = 0;
  for (const ImpactBand& b : self.bands) {
    EXPECT_EQ(b.tir_truth, 0u) << b.lo;
    EXPECT_EQ(b.tir_agree, b.glass_pixels) << b.lo;
    EXPECT_GT(b.glass_pixels, 0u) << b.lo;
    pixels += b.glass_pixels;
  }
  EXPECT_EQ(pixels, self.glass_pixels);

  const auto surface = glass_of(glass);
  const auto back =
      capture_glass_faces(*surface, glass_bounds(glass), eye.position, 256, kBackFaces);
  const ExitAgreement wyman =
      agreement(wyman05_exit_rays(*surface, *back, eye, resolution, params.index));
  size_t tir = 0;
  for (const ImpactBand& b : wyman.bands) tir += b.tir_method;
  EXPECT_EQ(tir, wyman.tir_method);
  std::printf("wyman05 TIR by band:");
  for (const ImpactBand& b : wyman.bands) std::printf(" %zu/%zu", b.tir_method, b.glass_pixels);
  std::printf("\n");
  EXPECT_GT(wyman.bands.back().tir_method, 0u);  // its blend overshoots the rim's thin chords
}

// Every refraction experiment sees its whole glass: no eye pixel on the image's border enters
// it, and the eye rays of a sphere and a torus graze the rim; the sphere and the torus are their
// closed forms, the Wuson its mesh.
TEST(RefractionRim, TheExperimentsFrameTheWholeGlassAndTheirTruth) {
  for (const char* name : {"refraction", "refraction_bounces", "refraction_face_maps"}) {
    const Plan plan = make_plan(
        read_descriptor(std::string(OCCAM_TEST_DATA) + "/../../experiments/" + name + ".toml"));
    std::set<std::string> seen;
    for (const Point& p : plan.points) {
      const SceneSettings& scene = p.settings.scene;
      if (!seen.insert(scene.reflector).second) continue;
      const Reflector glass =
          make_reflector(scene.reflector, scene.reflector_center, scene.reflector_radius);
      const Eye eye = aimed_eye(p, glass, scene.eye);
      const int resolution = 64;
      const auto surface = point_glass(p, glass);
      const RefractionPaths paths = trace_refraction_paths(
          *surface, glass_bounds(glass), eye, resolution, solid_refraction_params(p), {});
      for (uint32_t px : paths.pixel) {
        const int x = int(px % resolution), y = int(px / resolution);
        EXPECT_TRUE(x > 0 && y > 0 && x < resolution - 1 && y < resolution - 1)
            << name << " " << scene.reflector << " pixel " << px;
      }
      const double impact_max = *std::max_element(paths.impact.begin(), paths.impact.end());
      if (scene.reflector == "sphere") {
        EXPECT_EQ(surface->truth_name(), "analytic sphere") << name;
        EXPECT_GT(impact_max, 0.97) << name;
      } else if (scene.reflector == "torus") {
        EXPECT_EQ(surface->truth_name(), "analytic torus") << name;
        EXPECT_GT(impact_max, 0.95) << name;
      } else {
        EXPECT_EQ(surface->truth_name(), "Embree mesh") << name;
      }
    }
    EXPECT_FALSE(seen.empty()) << name;
  }
}

// An independent crossing finder for the smooth torus: march the implicit function's sign in
// steps well under the tube's radius, bisect, and take the normal from its gradient.
class MarchedTorus final : public GlassSurface {
 public:
  explicit MarchedTorus(const AnalyticPrimitive& torus) : torus_(torus) {}
  std::optional<GlassHit> hit(const Ray& ray) const override {
    const glm::dvec3 d = glm::normalize(ray.direction);
    const double step = 1e-3 * torus_.size.y, far = std::min(ray.t_max, 10.0);
    double t0 = ray.t_min, f0 = value(ray.origin + t0 * d);
    for (double t1 = t0 + step; t0 < far; t0 = t1, t1 += step) {
      const double f1 = value(ray.origin + t1 * d);
      if ((f0 < 0) != (f1 < 0)) {
        double lo = t0, hi = t1;
        for (int i = 0; i < 80; ++i) {
          const double mid = 0.5 * (lo + hi);
          ((value(ray.origin + mid * d) < 0) == (f0 < 0) ? lo : hi) = mid;
        }
        const glm::dvec3 p = ray.origin + 0.5 * (lo + hi) * d;
        return GlassHit{0.5 * (lo + hi) / glm::length(ray.direction), gradient(p)};
      }
      f0 = f1;
    }
    return std::nullopt;
  }
  std::string truth_name() const override { return "marched torus"; }

 private:
  double value(const glm::dvec3& p) const { return implicit_value(torus_, p); }
  glm::dvec3 gradient(const glm::dvec3& p) const {
    const double h = 1e-7;
    glm::dvec3 g;
    for (int a = 0; a < 3; ++a) {
      glm::dvec3 e(0.0);
      e[a] = h;
      g[a] = value(p + e) - value(p - e);
    }
    return glm::normalize(g);
  }
  AnalyticPrimitive torus_;
};

// The framing that sees the rim makes paths through the 96 x 32 mesh end in TIR where the smooth
// torus has none. The analytic torus's paths agree with the independent marcher's (whether TIR
// ends them, their reflections, their exit directions) on every eye ray the mesh ends by TIR and
// on a sample of the others; a smooth torus does reflect totally along its tube (a curved
// fibre's guiding), so only the marcher says where it has none. The analytic exits differ from
// the mesh's by the facets' tilt.
TEST(RefractionRim, TheSmoothTorusHasNoTirWhereOnlyItsMeshHas) {
  const Reflector mesh = make_reflector("torus", {2.2, 0, 0}, 0.8);
  const AnalyticPrimitive smooth = *smooth_reflector("torus", {2.2, 0, 0}, 0.8);
  const Eye eye = rim_eye(mesh);
  const int resolution = 96;
  SolidRefractionParams params;
  params.index = 1.5;
  const RefractionPaths faceted = trace_refraction_paths(mesh, eye, resolution, params, {});
  const auto analytic = glass_of(mesh, smooth);
  EXPECT_EQ(analytic->truth_name(), "analytic torus");
  EXPECT_EQ(faceted.truth, "Embree mesh");
  const auto camera = eye_camera(eye, resolution);
  const MarchedTorus marched(smooth);
  size_t mesh_tir = 0, facets_only = 0, checked = 0;
  std::vector<double> mesh_vs_smooth;
  for (size_t k = 0; k < faceted.paths.size(); ++k) {
    const RefractedPath& facets = faceted.paths[k];
    if (!facets.tir && k % 5 != 0) continue;
    const Ray eye_ray = eye_pixel_ray(*camera, faceted.pixel[k]);
    const RefractedPath exact = trace_solid_refraction(*analytic, {}, eye_ray, params);
    const RefractedPath check = trace_solid_refraction(marched, {}, eye_ray, params);
    ++checked;
    EXPECT_EQ(exact.tir, check.tir) << faceted.pixel[k];
    EXPECT_EQ(exact.end, check.end) << faceted.pixel[k];
    EXPECT_EQ(exact.bounces, check.bounces) << faceted.pixel[k];
    EXPECT_LT(angle(exact.exit_direction, check.exit_direction), 1e-5) << faceted.pixel[k];
    mesh_tir += facets.tir;
    facets_only += facets.tir && !check.tir;
    if (facets.end == PathEnd::kEscaped && exact.end == PathEnd::kEscaped)
      mesh_vs_smooth.push_back(angle(facets.exit_direction, exact.exit_direction));
  }
  const RefractionPaths smooth_paths =
      trace_refraction_paths(*analytic, glass_bounds(mesh), eye, resolution, params, {});
  const auto tir_of = [](const RefractionPaths& paths) {
    return size_t(std::count_if(paths.paths.begin(), paths.paths.end(),
                                [](const RefractedPath& p) { return p.tir; }));
  };
  std::printf(
      "torus, index 1.5, %d^2: TIR on %zu of %zu mesh paths, %zu of %zu smooth paths; "
      "%zu paths checked, %zu of the mesh's TIR not in the smooth torus\n",
      resolution, tir_of(faceted), faceted.paths.size(), tir_of(smooth_paths),
      smooth_paths.paths.size(), checked, facets_only);
  EXPECT_EQ(mesh_tir, tir_of(faceted));
  EXPECT_GT(facets_only, 5u);
  ASSERT_GT(mesh_vs_smooth.size(), 300u);
  std::nth_element(mesh_vs_smooth.begin(), mesh_vs_smooth.begin() + mesh_vs_smooth.size() / 2,
                   mesh_vs_smooth.end());
  EXPECT_GT(mesh_vs_smooth[mesh_vs_smooth.size() / 2], 0.01);  // radians, over half a degree
}

}  // namespace
}  // namespace occam
