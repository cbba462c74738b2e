// Adaptive subdivision for raster capture through cameras whose images of lines are curves: the
// output is crack-free, keeps its stated bound inside every triangle, and stays small where the
// camera needs little or no refinement.
#include <map>

#include <gtest/gtest.h>

#include "cameras/registry.h"
#include "capture/adaptive_subdivision.h"
#include "impostor/placement.h"
#include "scene/mesh_import.h"
#include "scene/procedural.h"
#include "support/report.h"

namespace occam {
namespace {

// A camera placed as the quickstart places its impostor camera: at the reflector's centre,
// aimed at the unit-sphere object.
std::unique_ptr<Camera<float>> quickstart_camera(const std::string& name, const BoundingSphere& s,
                                                 const ParamSet& overrides = {}) {
  ParamSet p = place_camera_at(name, {2.2, 0, 0}, s, 256);
  for (const auto& [key, value] : overrides.values()) p.set(key, value.value, value.where);
  return make_camera<float>(name, p);
}

ParamSet quickstart_spoc() {
  ParamSet p(SourceLocation{"quickstart.toml"});
  p.set("profile", std::string("bump"));
  p.set("displacement", 0.5);
  p.set("falloff_radius", 3.0);
  return p;
}

SubdivisionOptions capture_options(const BoundingSphere& s) {
  SubdivisionOptions o;  // as raster capture sets it
  o.min_edge = float(s.radius / 256);
  return o;
}

// Where the rasterizer draws the world point with barycentrics b: it interpolates 1/w affinely
// in the image (w = depth), so the image barycentrics are b weighted by w.
glm::vec2 drawn(const std::array<ImagePoint<float>, 3>& q, const glm::vec3& b) {
  glm::vec2 num(0);
  float den = 0;
  for (int k = 0; k < 3; ++k) {
    num += b[k] * q[k].depth * q[k].pixel;
    den += b[k] * q[k].depth;
  }
  return num / den;
}

TEST(AdaptiveSubdivision, TheMilkTruckNeedsFewTriangles) {
  // Regression: 3.6k triangles with large faces seen at grazing angles went past 8M triangles
  // (the midpoint error counted perspective foreshortening, and flat slivers split forever).
  TriangleMesh mesh = load_mesh("assimp:glTF/CesiumMilkTruck/CesiumMilkTruck.gltf");
  mesh.normalize_to_unit_sphere();
  const BoundingSphere s = mesh.bounding_sphere();
  for (const ParamSet& settings : {ParamSet{}, quickstart_spoc()}) {
    const auto camera = quickstart_camera("spoc", s, settings);
    const SubdivisionResult r = subdivide_for_camera(mesh, *camera, capture_options(s));
    EXPECT_LT(r.mesh.triangles.size(), 4 * mesh.triangles.size());
    EXPECT_LE(r.max_error_px, 0.5f);
    RecordProperty("triangles", std::to_string(r.mesh.triangles.size()));
  }
}

TEST(AdaptiveSubdivision, StraightImagesNeedNoSplitHoweverForeshortened) {
  // A plane seen nearly edge-on by a pinhole: its edges' world midpoints land far from their
  // image midpoints, yet the rasterizer draws them exactly, so nothing is split.
  TriangleMesh plane = make_plane(2.0, 1);
  BoundingSphere s = plane.bounding_sphere();
  const auto pinhole = make_camera<float>("pinhole", place_camera("pinhole", s, {1, 0.05, 0}, 256));
  const SubdivisionResult r = subdivide_for_camera(plane, *pinhole, capture_options(s));
  EXPECT_EQ(r.mesh.triangles.size(), plane.triangles.size());
  EXPECT_EQ(r.dropped, 0u);
  // And a SPOC without displacement is its reference pinhole.
  ParamSet still(SourceLocation{"test"});
  still.set("displacement", 0.0);
  const auto spoc = quickstart_camera("spoc", s, still);
  EXPECT_EQ(subdivide_for_camera(plane, *spoc, capture_options(s)).mesh.triangles.size(),
            plane.triangles.size());
}

TEST(AdaptiveSubdivision, KnownCaseTriangleCount) {
  // A 12-triangle box through the quickstart's SPOC: the count is pinned to a band, so a change
  // that over- or under-refines shows.
  const TriangleMesh box = make_box({0.5, 0.5, 0.5});
  const BoundingSphere s = box.bounding_sphere();
  const auto camera = quickstart_camera("spoc", s, quickstart_spoc());
  const SubdivisionResult r = subdivide_for_camera(box, *camera, capture_options(s));
  RecordProperty("triangles", std::to_string(r.mesh.triangles.size()));
  EXPECT_GT(r.mesh.triangles.size(), 100u);
  EXPECT_LT(r.mesh.triangles.size(), 3000u);
  EXPECT_EQ(r.dropped, 0u);
}

class SubdivisionOutput : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    mesh = make_sphere(1.0, 24, 12);  // closed, with shared vertices
    mesh.normalize_to_unit_sphere();
    sphere = mesh.bounding_sphere();
    ParamSet p = quickstart_spoc();
    p.set("profile", std::string(GetParam()));
    if (std::string(GetParam()) == "linear") p.set("displacement", 0.25);
    camera = quickstart_camera("spoc", sphere, p);
    result = subdivide_for_camera(mesh, *camera, capture_options(sphere));
  }
  TriangleMesh mesh;
  BoundingSphere sphere;
  std::unique_ptr<Camera<float>> camera;
  SubdivisionResult result;
};

TEST_P(SubdivisionOutput, IsCrackFree) {
  // Every edge of a closed input stays shared by exactly two triangles: a neighbour that split a
  // shared edge the other did not would leave a T-junction, an edge used once. Dropped triangles
  // (the linear profile's hole) open edges too, so count those edges only where none was dropped.
  ASSERT_GT(result.mesh.triangles.size(), mesh.triangles.size()) << "nothing was subdivided";
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (const glm::uvec3& t : result.mesh.triangles)
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = t[e], b = t[(e + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  size_t open = 0, over = 0;
  for (const auto& [edge, n] : uses) {
    open += n == 1;
    over += n > 2;
  }
  EXPECT_EQ(over, 0u);
  if (result.dropped == 0) {
    EXPECT_EQ(open, 0u);
  }
  RecordProperty("open_edges", std::to_string(open));
}

TEST_P(SubdivisionOutput, KeepsTheBoundInsideEveryTriangle) {
  // The split rule looks at edge midpoints only; inside the triangles the drawn point must stay
  // near the true image too, within 2x the bound (the interior of a curved patch deviates more
  // than its edges' midpoints: 1.65x measured for the quickstart's bump).
  const float bound = SubdivisionOptions{}.max_error_px;
  float worst = 0;
  for (const glm::uvec3& t : result.mesh.triangles) {
    std::array<ImagePoint<float>, 3> q;
    for (int k = 0; k < 3; ++k) q[k] = *camera->project(result.mesh.positions[t[k]]);
    for (const glm::vec3 b : {glm::vec3(1, 1, 1) / 3.0f, glm::vec3(0.6f, 0.2f, 0.2f),
                              glm::vec3(0.2f, 0.6f, 0.2f), glm::vec3(0.2f, 0.2f, 0.6f),
                              glm::vec3(0.5f, 0.25f, 0.25f), glm::vec3(0.25f, 0.5f, 0.25f)}) {
      const glm::vec3 x = b.x * result.mesh.positions[t.x] + b.y * result.mesh.positions[t.y] +
                          b.z * result.mesh.positions[t.z];
      const auto truth = camera->project(x);
      if (!truth) continue;
      worst = std::max(worst, glm::distance(truth->pixel, drawn(q, b)));
    }
  }
  EXPECT_LE(result.max_error_px, bound);
  EXPECT_LT(worst, 2.0f * bound);
  RecordProperty("worst_interior_px", testing::sci(worst));
}

INSTANTIATE_TEST_SUITE_P(Spoc, SubdivisionOutput, ::testing::Values("bump", "linear"));

}  // namespace
}  // namespace occam
