// The Vulkan raster capture against the exact Embree capture through the same camera.
#include <gtest/gtest.h>

#include "cameras/registry.h"
#include "capture/exact_capture.h"
#include "capture/impostor_compare.h"
#include "capture/raster_capture.h"
#include "render/placement.h"
#include "scene/mesh_import.h"
#include "support/gpu.h"
#include "support/report.h"

namespace occam {
namespace {

struct RasterCase {
  const char* camera;
  const char* mesh;
};

void PrintTo(const RasterCase& c, std::ostream* os) {
  *os << c.camera << " on " << c.mesh;
}

class RasterAgainstExact : public testing::GpuTest,
                           public ::testing::WithParamInterface<RasterCase> {};

TEST_P(RasterAgainstExact, DepthAgreesPerTexel) {
  const RasterCase c = GetParam();
  Scene scene;
  scene.objects.push_back({c.mesh, load_mesh(c.mesh)});
  const ParamSet params = place_camera(c.camera, scene.bounding_sphere(), {0.3, 0.35, 1.0}, 256);
  const auto camera_f = make_camera<float>(c.camera, params);
  const auto camera_d = make_camera<double>(c.camera, params);
  RasterCapture raster(context(), c.camera, 256, 256);
  const ImpostorImage rastered = raster.capture(scene, *camera_f);
  const EmbreeTracer tracer(scene);
  const ImpostorImage exact = exact_capture(scene, tracer, *camera_d);
  const ImpostorAgreement a = compare(rastered, exact);

  ASSERT_GT(a.reference_covered, 2000u) << "the mesh should fill part of the image";
  // Both sample at texel centres; they may differ only where an edge passes within rounding of a
  // centre.
  EXPECT_GT(a.coverage_agreement, 0.999);
  EXPECT_GT(double(a.same_triangle) / a.both_covered, 0.995);
  // Interpolated float depth against float Embree: a few ulps.
  EXPECT_LT(a.same_triangle_max, 2e-5);
  EXPECT_LT(a.both_p99, 1e-5);
  RecordProperty("coverage_agreement", testing::sci(a.coverage_agreement));
  RecordProperty("same_triangle_max", testing::sci(a.same_triangle_max));
  RecordProperty("both_p99", testing::sci(a.both_p99));
  for (size_t i = 0; i < rastered.size(); ++i)
    if (rastered.covered(i)) {
      ASSERT_TRUE(std::isfinite(rastered.depth[i]));
    }
}

INSTANTIATE_TEST_SUITE_P(RealMeshes, RasterAgainstExact,
                         ::testing::Values(RasterCase{"pinhole", "assimp:PLY/Wuson.ply"},
                                           RasterCase{"pinhole", "assimp:OBJ/spider.obj"},
                                           RasterCase{"orthographic", "assimp:PLY/Wuson.ply"},
                                           RasterCase{"graph", "assimp:PLY/Wuson.ply"},
                                           RasterCase{"graph", "assimp:OBJ/spider.obj"}),
                         [](const auto& param_info) {
                           return std::string(param_info.param.camera) + "_" +
                                  std::to_string(param_info.index);
                         });

}  // namespace
}  // namespace occam
