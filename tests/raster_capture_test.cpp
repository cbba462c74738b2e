// The Vulkan raster capture against the exact Embree capture through the same camera.
#include <gtest/gtest.h>

#include "cameras/registry.h"
#include "capture/exact_capture.h"
#include "capture/raster_capture.h"
#include "impostor/placement.h"
#include "metrics/impostor_compare.h"
#include "scene/mesh_import.h"
#include "scene/procedural.h"
#include "support/gpu.h"
#include "support/report.h"
#include "support/test_cameras.h"

namespace occam {
namespace {

// Bounds for cameras that raster capture subdivides. Measured for the SPOC's defaults at 256^2:
// coverage 99.93% (Wuson) and 99.84% (spider), same triangle 95.5% and 92.9%, same-triangle
// relative depth error at most 1.4e-2 and 6.6e-3, p99 over both 4.0e-3 and 2.4e-2 (the spider's
// thin legs: a texel beside a leg may see the leg or the ground behind it). Its bump profile
// (displacement 0.5, falloff 3): coverage 99.99% and 99.97%, same triangle 98.9% and 98.6%,
// same-triangle max 8.7e-3 and 3.0e-3, p99 1.4e-3 and 1.1e-3.
constexpr double kSubdividedCoverage = 0.998;
constexpr double kSubdividedSameTriangle = 0.9;
constexpr double kSubdividedSameTriangleMax = 5e-2;
constexpr double kSubdividedDepthP99 = 5e-2;

struct RasterCase {
  CameraEntry camera;
  std::string mesh;
  std::string set;     // "" for the camera's defaults
  ParamSet overrides;  // of the placement
};

void PrintTo(const RasterCase& c, std::ostream* os) {
  *os << c.camera.name << (c.set.empty() ? "" : "_" + c.set) << " on " << c.mesh;
}

// The SPOC's bump profile as the quickstart sets it (its default is the linear profile).
ParamSet spoc_bump() {
  ParamSet p(SourceLocation{"raster_capture_test"});
  p.set("profile", std::string("bump"));
  p.set("displacement", 0.5);
  p.set("falloff_radius", 3.0);
  return p;
}

// Every registered (and test-only) camera that declares raster capture, on two real meshes: a
// new camera is held to the exact capture with no edit here. The SPOC also with its bump.
std::vector<RasterCase> raster_cases() {
  std::vector<RasterCase> cases;
  const BoundingSphere unit{{0, 0, 0}, 1.0};
  for (const CameraEntry& e : testing::suite_cameras())
    if (make_camera<float>(e, place_camera(e, unit, {0.3, 0.35, 1.0}, 256))->caps().raster_capture)
      for (const char* mesh : {"assimp:PLY/Wuson.ply", "assimp:OBJ/spider.obj"}) {
        cases.push_back({e, mesh, "", {}});
        if (e.name == "spoc") cases.push_back({e, mesh, "bump", spoc_bump()});
      }
  return cases;
}

class RasterAgainstExact : public testing::GpuTest,
                           public ::testing::WithParamInterface<RasterCase> {};

TEST_P(RasterAgainstExact, DepthAgreesPerTexel) {
  const RasterCase c = GetParam();
  Scene scene;
  scene.objects.push_back({c.mesh, load_mesh(c.mesh)});
  ParamSet params = place_camera(c.camera, scene.bounding_sphere(), {0.3, 0.35, 1.0}, 256);
  for (const auto& [key, value] : c.overrides.values()) params.set(key, value.value, value.where);
  const auto camera_f = make_camera<float>(c.camera, params);
  const auto camera_d = make_camera<double>(c.camera, params);
  RasterCapture raster(context(), c.camera.name, 256, 256);
  const ImpostorImage rastered = raster.capture(scene, *camera_f);
  const EmbreeTracer tracer(scene);
  const ImpostorImage exact = exact_capture(scene, tracer, *camera_d);
  const ImpostorAgreement a = compare(rastered, exact);

  ASSERT_GT(a.reference_covered, 2000u) << "the mesh should fill part of the image";
  RecordProperty("coverage_agreement", testing::sci(a.coverage_agreement));
  RecordProperty("same_triangle", testing::sci(double(a.same_triangle) / a.both_covered));
  RecordProperty("same_triangle_max", testing::sci(a.same_triangle_max));
  RecordProperty("both_p99", testing::sci(a.both_p99));
  if (camera_f->caps().lines_image_to_lines) {
    // Both sample at texel centres; they may differ only where an edge passes within rounding of
    // a centre.
    EXPECT_GT(a.coverage_agreement, 0.999);
    EXPECT_GT(double(a.same_triangle) / a.both_covered, 0.995);
    // Interpolated float depth against float Embree: a few ulps.
    EXPECT_LT(a.same_triangle_max, 2e-5);
    EXPECT_LT(a.both_p99, 1e-5);
  } else {
    // Subdivided: edges are drawn within the subdivision's bound (0.5 px at edge midpoints, under
    // 1 px inside), so texels near silhouettes and triangle edges may differ; the depth is that
    // of a surface point imaging within that bound of the texel.
    EXPECT_GT(a.coverage_agreement, kSubdividedCoverage);
    EXPECT_GT(double(a.same_triangle) / a.both_covered, kSubdividedSameTriangle);
    EXPECT_LT(a.same_triangle_max, kSubdividedSameTriangleMax);
    EXPECT_LT(a.both_p99, kSubdividedDepthP99);
  }
  for (size_t i = 0; i < rastered.size(); ++i)
    if (rastered.covered(i)) {
      ASSERT_TRUE(std::isfinite(rastered.depth[i]));
    }
}

INSTANTIATE_TEST_SUITE_P(Registry, RasterAgainstExact, ::testing::ValuesIn(raster_cases()),
                         [](const auto& param_info) {
                           const RasterCase& c = param_info.param;
                           return std::string(c.camera.name) + (c.set.empty() ? "" : "_" + c.set) +
                                  "_" + std::to_string(param_info.index);
                         });

class RasterSubdivision : public testing::GpuTest {
 protected:
  // Triangles a 128^2 capture of a 12-triangle box draws, the camera 1.5 bounding radii out.
  size_t triangles_drawn(const CameraEntry& entry) {
    Scene scene;
    scene.objects.push_back({"box", make_box({0.5, 0.5, 0.5})});
    const auto camera = make_camera<float>(
        entry, place_camera(entry, scene.bounding_sphere(), {0.3, 0.35, 1.0}, 128, 1.5));
    RasterCapture raster(context(), entry.name, 128, 128);
    CaptureTiming timing;
    const ImpostorImage image = raster.capture(scene, *camera, &timing);
    EXPECT_GT(image.covered_count(), 1000u) << entry.name << " should see the box";
    return timing.triangles_drawn;
  }
};

TEST_F(RasterSubdivision, NothingInTheDomainIsAnEmptyImpostor) {
  // One zero-area triangle through the object's centre, which is the SPOC's pole: the pole has
  // no image under the linear profile, so subdivision drops the triangle. As the pinhole (which
  // draws nothing of it), the SPOC gives an empty impostor, and says what it dropped.
  TriangleMesh sliver;
  sliver.positions = {{-1, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  sliver.triangles = {{0, 1, 2}};
  Scene scene;
  scene.objects.push_back({"sliver", sliver});
  for (const char* name : {"spoc", "pinhole"}) {
    const auto camera =
        make_camera<float>(name, place_camera(name, scene.bounding_sphere(), {0.3, 0.35, 1}, 64));
    RasterCapture raster(context(), name, 64, 64);
    CaptureTiming timing;
    const ImpostorImage image = raster.capture(scene, *camera, &timing);
    EXPECT_EQ(image.covered_count(), 0u) << name;
    EXPECT_EQ(timing.triangles_dropped, std::string(name) == "spoc" ? 1u : 0u) << name;
  }
}

TEST_F(RasterSubdivision, FollowsTheImagesOfLinesNotTheRayShape) {
  // The fisheye's rays are straight (linear_rays, piecewise_linear_rays), but its images of
  // straight edges are curves: its capture must subdivide. The pinhole's must not.
  const CameraEntry fisheye = camera_entry<FisheyeCamera>();
  ASSERT_TRUE(make_camera<float>(fisheye, {})->caps().piecewise_linear_rays);
  EXPECT_GT(triangles_drawn(fisheye), 12u * 2);
  EXPECT_EQ(triangles_drawn(find_camera("pinhole")), 12u);
}

}  // namespace
}  // namespace occam
