// The cube-map methods' [intersect] keys: each reaches its field, only the points of the methods
// that read it carry it (so no other point's id changes), a probe off the reflector's centre is a
// cube map of its own, and a bad value is an error naming the key and what it expects.
#include <gtest/gtest.h>

#include "experiment/plan/plan.h"
#include "experiment/spec/descriptor.h"
#include "experiment/spec/point_settings.h"

namespace occam {
namespace {

std::string descriptor(const std::string& intersect) {
  return R"(
[experiment]
name = "probes"

[scene]
object = "procedural:sphere"
eye_resolution = 16

[impostor]
resolution = 32

[metrics]
ground_truth = false

[intersect]
)" + intersect +
         R"(

[sweep]
"intersect.method" = ["parallax_cube", "distance_impostor", "envmap", "curve"]
)";
}

const Point& point_of(const Plan& plan, Method m) {
  for (const Point& p : plan.points)
    if (p.settings.intersect.method == m) return p;
  throw Error("no point of " + std::string(method_name(m)));
}

TEST(CubeProbeSettings, KeysReachOnlyThePointsOfTheMethodsThatReadThem) {
  const Plan plan = make_plan(parse_descriptor(descriptor(R"(probe_offset = [0.25, 0.0, 0.0]
proxy = "box"
proxy_scale = 1.5
iterations = 5)"),
                                               "probes.toml"));
  ASSERT_EQ(plan.points.size(), 4u);
  const Point& parallax = point_of(plan, Method::kParallaxCube);
  EXPECT_EQ(parallax.settings.intersect.probe.probe_offset, glm::dvec3(0.25, 0, 0));
  EXPECT_EQ(parallax.settings.intersect.probe.proxy, ProbeProxy::kBox);
  EXPECT_DOUBLE_EQ(parallax.settings.intersect.probe.proxy_scale, 1.5);
  EXPECT_EQ(parallax.params.count("intersect.iterations"), 0u);
  const Point& distance = point_of(plan, Method::kDistanceImpostor);
  EXPECT_EQ(distance.settings.intersect.probe.iterations, 5);
  EXPECT_EQ(distance.params.count("intersect.probe_offset"), 1u);
  EXPECT_EQ(distance.params.count("intersect.proxy"), 0u);
  for (Method m : {Method::kEnvmap, Method::kCurve})
    for (const char* key : {"intersect.probe_offset", "intersect.proxy", "intersect.proxy_scale",
                            "intersect.iterations"})
      EXPECT_EQ(point_of(plan, m).params.count(key), 0u) << method_name(m) << " " << key;
  // Its own probe is its own cube map; envmap's is at the reflector's centre.
  EXPECT_NE(parallax.envmap_key, point_of(plan, Method::kEnvmap).envmap_key);
  EXPECT_EQ(parallax.envmap_key, distance.envmap_key);
  EXPECT_TRUE(parallax.capture_key.empty());
}

TEST(CubeProbeSettings, AtTheReflectorsCentreTheyShareEnvmapsCubeMap) {
  const Plan plan = make_plan(parse_descriptor(descriptor(""), "probes.toml"));
  const std::string& envmap = point_of(plan, Method::kEnvmap).envmap_key;
  EXPECT_FALSE(envmap.empty());
  EXPECT_EQ(point_of(plan, Method::kParallaxCube).envmap_key, envmap);
  EXPECT_EQ(point_of(plan, Method::kDistanceImpostor).envmap_key, envmap);
  EXPECT_EQ(point_of(plan, Method::kParallaxCube).params.at("impostor.camera"),
            ParamValue(std::string("cube")));
}

TEST(CubeProbeSettings, BadValuesNameTheKeyAndWhatItExpects) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"proxy_scale = -1.0", "proxy_scale"},
      {"proxy_scale = 0.0", "proxy_scale"},
      {"iterations = 0", "iterations"},
      {"iterations = 100000", "iterations"},
      {"probe_offset = [nan, 0.0, 0.0]", "probe_offset"},
      {"probe_offset = [0.0, inf, 0.0]", "probe_offset"},
      {"proxy = \"cone\"", "proxy"}};
  for (const auto& [line, key] : bad) {
    try {
      make_plan(parse_descriptor(descriptor(line), "probes.toml"));
      ADD_FAILURE() << line << " was accepted";
    } catch (const Error& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("probes.toml:"), std::string::npos) << m;
      EXPECT_NE(m.find("key '" + key + "'"), std::string::npos) << m;
      EXPECT_NE(m.find("expected"), std::string::npos) << m;
    }
  }
}

}  // namespace
}  // namespace occam
