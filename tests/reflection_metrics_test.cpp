// evaluate() (metrics/reflection_metrics.h) on hand-made rays, truth and answers, each built so
// that the definitions of docs/metrics.md and an easier one disagree: errors of no hit are
// undefined, the all-rays errors count a miss, every truth hit is covered, a wrong surface or
// missed, and the shares of two methods of one scene have the same denominators.
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "cameras/registry.h"
#include "impostor/placement.h"
#include "metrics/metrics_json.h"
#include "metrics/miss_penalty.h"
#include "metrics/reflection_metrics.h"

namespace occam {
namespace {

constexpr double kTruthT = 2.0;  // every truth hit lies 2 units along its ray

// One ray per eye pixel of a row, parallel along +z from x in [-0.5, 0.5); the truth hits
// object `truth_object[i]` (or nothing for Hit::kNone) at t = 2, facing the rays.
struct Bench {
  SecondaryRays rays;
  std::vector<Hit> truth;
  Scene scene;
  ReferenceSet reference;

  explicit Bench(const std::vector<uint32_t>& truth_object, double texel_footprint = 0.01) {
    const size_t n = truth_object.size();
    rays.width = int(n);
    rays.height = 1;
    for (size_t i = 0; i < n; ++i) {
      rays.rays.push_back({{-0.5 + double(i) / double(n), 0.0, 0.0}, {0.0, 0.0, 1.0}});
      rays.pixel.push_back(uint32_t(i));
      Hit h;
      if (truth_object[i] != Hit::kNone) {
        h.t = kTruthT;
        h.object = truth_object[i];
        h.normal = {0.0f, 0.0f, -1.0f};
      }
      truth.push_back(h);
    }
    scene.objects.resize(2);
    reference.camera = make_camera<double>(
        "pinhole", place_camera_at("pinhole", {0, 0, -1}, {{0, 0, kTruthT}, 1.5}, 64));
    reference.in_band.assign(n, 0);
    reference.hidden.assign(n, 0);
    reference.first_surface.assign(n, 0.0);
    reference.texel_footprint = texel_footprint;
  }

  glm::vec3 truth_point(size_t i) const {
    return glm::vec3(rays.rays[i].origin + truth[i].t * rays.rays[i].direction);
  }
};

// A hit at `offset` (world units, along x) from ray i's truth point, on object `object`.
RayOutcome hit(const Bench& b, size_t i, float offset, uint32_t object) {
  RayOutcome o;
  o.reason = EndReason::kHit;
  o.position = b.truth_point(i) + glm::vec3(offset, 0.0f, 0.0f);
  o.t = float(glm::distance(glm::dvec3(o.position), b.rays.rays[i].origin));
  o.texel = object + 1;  // the texel id is the object + 1 (texels() below)
  return o;
}

RayOutcome hit_at(const Bench& b, size_t i, const glm::vec3& p, uint32_t object) {
  RayOutcome o = hit(b, i, 0.0f, object);
  o.position = p;
  return o;
}

RayOutcome miss() {
  return RayOutcome{};
}

TexelSource texels() {
  return {[](uint32_t) { return glm::vec3(0.5f); }, [](uint32_t) { return glm::vec3(0, 0, -1); },
          [](uint32_t t) { return t; }, [](uint32_t) { return TexelSource::kNoTriangle; }};
}

MethodMetrics score(const Bench& b, const std::vector<RayOutcome>& outcomes,
                    double tolerance = 0.05) {
  const ReferenceView view{b.rays, b.truth, b.scene, b.reference, 1.0, tolerance};
  return evaluate(view, "test", outcomes, texels());
}

// The user's edge-on triangle: 198 truth hits, none answered. Nothing was measured, so nothing
// is perfect: the hit-only errors are null, the all-rays errors the penalties.
TEST(ReflectionMetrics, ANoHitPointHasUndefinedErrorsNotZero) {
  const Bench b(std::vector<uint32_t>(198, 0));
  const MethodMetrics m = score(b, std::vector<RayOutcome>(198, miss()));
  const nlohmann::json j = to_json(m);
  EXPECT_EQ(j["truth_hits"], 198);
  EXPECT_EQ(j["hits"], 0);
  EXPECT_EQ(j["coverage"], 0.0);
  for (const char* key :
       {"t_error_mean", "position_error_mean", "position_error_p95", "angle_error_deg_mean",
        "normal_error_deg_mean", "pixel_error_mean", "pixel_error_p95"})
    EXPECT_TRUE(j[key].is_null()) << key << " = " << j[key];
  EXPECT_EQ(j["position_error_all_mean"], kMissPositionPenaltyRadii);
  EXPECT_EQ(j["position_error_all_p95"], kMissPositionPenaltyRadii);
  EXPECT_EQ(j["t_error_all_mean"], kMissTPenaltyRadii);
  EXPECT_EQ(j["normal_error_all_deg_mean"], kMissNormalPenaltyDeg);
  EXPECT_NEAR(j["angle_error_all_deg_mean"].get<double>(),
              std::atan(1.0 / kTruthT) * 180.0 / std::numbers::pi, 1e-9);
  EXPECT_NEAR(j["pixel_error_all_mean"].get<double>(), 1.0 / 0.01, 1e-9);
}

// Without a texel footprint no radius converts to reference pixels: that penalty, and the
// all-rays pixel error, are undefined, the others not.
TEST(ReflectionMetrics, NoTexelFootprintLeavesTheAllRaysPixelErrorUndefined) {
  const Bench b(std::vector<uint32_t>(4, 0), 0.0);
  const nlohmann::json j = to_json(score(b, {hit(b, 0, 0.0f, 0), miss(), miss(), miss()}));
  EXPECT_TRUE(j["pixel_error_all_mean"].is_null());
  EXPECT_TRUE(j["pixel_error_all_p95"].is_null());
  EXPECT_TRUE(j["pixel_error_mean"].is_number());
  EXPECT_DOUBLE_EQ(j["position_error_all_mean"].get<double>(), 0.75);
}

// A method that answers a tenth of the rays almost exactly looks best over its hits; over every
// truth hit the method that answers all of them slightly off is far better.
TEST(ReflectionMetrics, AnsweringFewRaysAccuratelyDoesNotBeatAnsweringAll) {
  const size_t n = 100;
  const Bench b(std::vector<uint32_t>(n, 0));
  std::vector<RayOutcome> few, all;
  for (size_t i = 0; i < n; ++i) {
    few.push_back(i % 10 == 0 ? hit(b, i, 0.001f, 0) : miss());
    all.push_back(hit(b, i, 0.01f, 0));
  }
  const MethodMetrics f = score(b, few), a = score(b, all);
  ASSERT_TRUE(f.position_error_mean && a.position_error_mean);
  EXPECT_LT(*f.position_error_mean, *a.position_error_mean);  // the hit-only axis rewards missing
  ASSERT_TRUE(f.position_error_all_mean && a.position_error_all_mean);
  EXPECT_GT(*f.position_error_all_mean, *a.position_error_all_mean);
  EXPECT_NEAR(*f.position_error_all_mean, (10 * 0.001 + 90 * kMissPositionPenaltyRadii) / 100,
              1e-7);
  EXPECT_NEAR(*a.position_error_all_mean, 0.01, 1e-6);
  EXPECT_EQ(*f.position_error_all_p95, kMissPositionPenaltyRadii);
  EXPECT_GT(*f.t_error_all_mean, *a.t_error_all_mean);
  EXPECT_GT(*f.angle_error_all_deg_mean, *a.angle_error_all_deg_mean);
  EXPECT_GT(*f.normal_error_all_deg_mean, *a.normal_error_all_deg_mean);
  EXPECT_GT(*f.pixel_error_all_mean, *a.pixel_error_all_mean);
}

// A hit farther off than a miss would cost scores the penalty, not more.
TEST(ReflectionMetrics, AHitScoresAtMostTheMissPenalty) {
  const Bench b(std::vector<uint32_t>(2, 0));
  const MethodMetrics m = score(b, {hit(b, 0, 3.0f, 0), miss()});
  EXPECT_NEAR(*m.position_error_mean, 3.0, 1e-6);
  EXPECT_EQ(*m.position_error_all_mean, kMissPositionPenaltyRadii);
  EXPECT_EQ(*m.t_error_all_mean, kMissTPenaltyRadii);
}

// One threshold: with a tolerance above 0.02 bounding radii, a hit 0.03 off is covered and no
// wrong surface; below it, a hit 0.01 off is a wrong surface, not nothing; a hit within the
// tolerance on another object is a wrong surface, not covered.
TEST(ReflectionMetrics, EveryTruthHitIsCoveredAWrongSurfaceOrMissedOnce) {
  const Bench b({0, 0, 0, 1, 0, Hit::kNone, 0});
  const std::vector<RayOutcome> outcomes = {hit(b, 0, 0.03f, 0),
                                            hit(b, 1, 0.0f, 1),
                                            hit(b, 2, 0.2f, 0),
                                            hit(b, 3, 0.001f, 1),
                                            miss(),
                                            miss(),
                                            hit(b, 6, 0.01f, 0)};
  const auto partition = [](const MethodMetrics& m) {
    return m.covered + m.wrong_surfaces + (m.truth_hits - m.both_hit);
  };
  const MethodMetrics wide = score(b, outcomes, 0.05);
  EXPECT_EQ(wide.truth_hits, 6u);
  EXPECT_EQ(wide.covered, 3u);         // rays 0, 3 and 6
  EXPECT_EQ(wide.wrong_surfaces, 2u);  // ray 1 (the other object), ray 2 (too far)
  EXPECT_EQ(partition(wide), wide.truth_hits);
  const MethodMetrics narrow = score(b, outcomes, 0.005);
  EXPECT_EQ(narrow.covered, 1u);         // ray 3
  EXPECT_EQ(narrow.wrong_surfaces, 4u);  // rays 0 and 6 are now past the tolerance
  EXPECT_EQ(partition(narrow), narrow.truth_hits);
  const nlohmann::json j = to_json(narrow);
  EXPECT_EQ(j["wrong_surface_rate"], 4.0 / 6.0);
  EXPECT_EQ(j["coverage"], 1.0 / 6.0);
}

// Two methods on one scene: the false-hit rate is over the rays the truth misses and the
// wrong-surface rate over the truth hits, whatever each method hits.
TEST(ReflectionMetrics, TwoMethodsOfOneSceneShareTheDenominators) {
  std::vector<uint32_t> objects(20, 0);
  for (size_t i = 10; i < 20; ++i) objects[i] = Hit::kNone;
  const Bench b(objects);
  std::vector<RayOutcome> eager, sparse;
  for (size_t i = 0; i < 20; ++i) {
    const glm::vec3 ahead = glm::vec3(b.rays.rays[i].origin) + glm::vec3(0, 0, 2);
    eager.push_back(i < 10 ? hit(b, i, i < 4 ? 0.5f : 0.0f, 0) : hit_at(b, i, ahead, 0));
    sparse.push_back(i < 5     ? hit(b, i, i == 0 ? 0.5f : 0.0f, 0)
                     : i >= 18 ? hit_at(b, i, ahead, 0)
                               : miss());
  }
  const nlohmann::json e = to_json(score(b, eager)), s = to_json(score(b, sparse));
  EXPECT_EQ(e["truth_misses"], 10);
  EXPECT_EQ(s["truth_misses"], 10);
  EXPECT_EQ(e["false_hits"], 10);
  EXPECT_EQ(s["false_hits"], 2);
  EXPECT_EQ(e["false_hit_rate"], 10.0 / 10.0);  // not 10 of its 20 hits
  EXPECT_EQ(s["false_hit_rate"], 2.0 / 10.0);   // not 2 of its 7
  EXPECT_EQ(e["wrong_surfaces"], 4);
  EXPECT_EQ(s["wrong_surfaces"], 1);
  EXPECT_EQ(e["wrong_surface_rate"], 4.0 / 10.0);
  EXPECT_EQ(s["wrong_surface_rate"], 1.0 / 10.0);  // not 1 of the 5 it hit
}

// A scene whose truth hits nothing has no shares over truth hits and no errors at all.
TEST(ReflectionMetrics, NoTruthHitsLeavesEveryErrorUndefined) {
  const Bench b(std::vector<uint32_t>(3, Hit::kNone));
  const nlohmann::json j = to_json(score(b, {miss(), hit_at(b, 1, {0, 0, 2}, 0), miss()}));
  EXPECT_TRUE(j["wrong_surface_rate"].is_null());
  EXPECT_EQ(j["false_hit_rate"], 1.0 / 3.0);
  for (const char* key : {"position_error_all_mean", "t_error_all_mean", "angle_error_all_deg_mean",
                          "normal_error_all_deg_mean", "pixel_error_all_mean"})
    EXPECT_TRUE(j[key].is_null()) << key;
}

}  // namespace
}  // namespace occam
