// Procedural objects sized by their [shape] keys: the mesh and the analytic surface are the same
// shape, as given, and planning gives each point only the keys its object reads.
#include <gtest/gtest.h>

#include "experiment/plan/plan.h"
#include "experiment/spec/descriptor.h"
#include "groundtruth/analytic_tracer.h"
#include "groundtruth/embree_tracer.h"
#include "groundtruth/ray_sets.h"
#include "scene/object_source.h"

namespace occam {
namespace {

ShapeParams shape(std::map<std::string, ParamValue> values) {
  std::map<std::string, LocatedValue> located;
  for (auto& [k, v] : values) located[k] = {std::move(v), SourceLocation{"test"}};
  return ShapeParams(std::move(located));
}

TEST(ShapeParameters, TheTorusTakesItsRadiiAndAxis) {
  const ShapeParams thin = shape({{"torus_major", 0.5},
                                  {"torus_minor", 0.1},
                                  {"torus_axis", glm::dvec3(0, 1, 0)},
                                  {"level", int64_t(64)}});
  const TriangleMesh mesh = load_object("procedural:torus", {"test"}, nullptr, thin);
  for (const glm::vec3& v : mesh.positions) {
    // About the y axis: the tube's centre line is the circle of radius 0.5 in y = 0.
    const double ring = std::hypot(double(v.x), double(v.z));
    EXPECT_NEAR(std::hypot(ring - 0.5, double(v.y)), 0.1, 1e-6);
  }
  const std::vector<AnalyticPrimitive> exact = analytic_shapes("procedural:torus", thin);
  ASSERT_EQ(exact.size(), 1u);
  EXPECT_EQ(exact[0].size, glm::dvec3(0.5, 0.1, 0.0));
  // The analytic truth is the surface the mesh tessellates, not the default one.
  Scene scene;
  scene.objects.push_back({"torus", mesh});
  const EmbreeTracer tracer(scene);
  size_t same = 0, hits = 0;
  double sum = 0;
  const std::vector<Ray> rays = aimed_rays(scene, 2000, 5);
  for (const Ray& r : rays) {
    const Hit a = trace_analytic(exact, r), e = tracer.trace(r);
    same += a.hit() == e.hit();
    if (a.hit() && e.hit()) ++hits, sum += std::abs(a.t - e.t);
  }
  EXPECT_GT(hits, 200u);
  // The tessellation's chords (level 64): about 1e-4 of the tube, more on grazing rays.
  EXPECT_LT(sum / double(hits), 2e-4);
  EXPECT_GT(double(same) / double(rays.size()), 0.99);
}

TEST(ShapeParameters, TheTwoSpheresTakeTheirCentresAndRadii) {
  const glm::dvec3 back(-1, 0, 0), front(2, 1, 0);
  const ShapeParams far_apart = shape({{"back_center", back},
                                       {"back_radius", 0.5},
                                       {"front_center", front},
                                       {"front_radius", 0.25}});
  const TriangleMesh mesh = load_object("procedural:two_spheres", {"test"}, nullptr, far_apart);
  size_t on_back = 0, on_front = 0;
  for (const glm::vec3& v : mesh.positions) {
    const double to_back = glm::length(glm::dvec3(v) - back) - 0.5;
    const double to_front = glm::length(glm::dvec3(v) - front) - 0.25;
    on_back += std::abs(to_back) < 1e-6;
    on_front += std::abs(to_front) < 1e-6;
  }
  EXPECT_EQ(on_back + on_front, mesh.positions.size());
  EXPECT_GT(on_back, 0u);
  EXPECT_GT(on_front, 0u);
}

TEST(ShapeParameters, TheLevelSetsEveryPartsTessellation) {
  const TriangleMesh coarse =
      load_object("procedural:sphere", {"test"}, nullptr, shape({{"level", int64_t(8)}}));
  const TriangleMesh fine =
      load_object("procedural:sphere", {"test"}, nullptr, shape({{"level", int64_t(96)}}));
  const TriangleMesh own = load_object("procedural:sphere", {"test"});
  EXPECT_EQ(coarse.triangle_count(),
            tessellate(analytic_shapes("procedural:sphere")[0], 8).triangle_count());
  EXPECT_LT(coarse.triangle_count(), own.triangle_count());
  EXPECT_GT(fine.triangle_count(), own.triangle_count());
}

TEST(ShapeParameters, ABadSizeIsAnErrorAtItsKey) {
  std::map<std::string, LocatedValue> values;
  values["torus_minor"] = {0.9, SourceLocation{"scene.toml", 12}};
  try {
    load_object("procedural:torus", {"test"}, nullptr, ShapeParams(values));
    ADD_FAILURE() << "a torus whose tube crosses its axis was built";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scene.toml:12"), std::string::npos) << what;
    EXPECT_NE(what.find("key 'shape.torus_minor' = 0.9"), std::string::npos) << what;
  }
}

const std::string kSweep = std::string(OCCAM_TEST_DATA) + "/sweep_stride.toml";

TEST(ShapeParameters, PointsCarryOnlyTheKeysTheirObjectReads) {
  Descriptor d = read_descriptor(kSweep);
  d.axes.clear();
  SweepAxis objects;
  objects.keys = {"scene.object"};
  for (const char* o : {"procedural:sphere", "procedural:torus"})
    objects.values.push_back({{std::string(o), {"test"}}});
  d.axes.push_back(objects);
  SweepAxis tube;
  tube.keys = {"shape.torus_minor"};
  for (double v : {0.1, 0.2}) tube.values.push_back({{v, {"test"}}});
  d.axes.push_back(tube);
  const Plan plan = make_plan(d);
  // The sphere's point is not doubled by an axis it does not read; each torus is its own scene.
  ASSERT_EQ(plan.points.size(), 3u);
  EXPECT_EQ(plan.stages[StageId::kScene], 3u);
  for (const Point& p : plan.points) {
    const bool torus = p.text("scene.object") == "procedural:torus";
    EXPECT_EQ(p.params.count("shape.torus_minor"), torus ? 1u : 0u);
    EXPECT_EQ(p.params.count("shape.level"), 1u);  // both read the level
  }
}

}  // namespace
}  // namespace occam
