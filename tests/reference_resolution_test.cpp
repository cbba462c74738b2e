// The reference's band and the hit tolerance in world units are one length per scene, the same at
// every impostor resolution; in texels (metrics.band_unit, metrics.hit_tolerance_unit) they follow
// the impostor's resolution as before (docs/metrics.md, Why world units).
#include <gtest/gtest.h>

#include "experiment/plan/plan.h"
#include "experiment/run/stages.h"
#include "experiment/spec/descriptor.h"

namespace occam {
namespace {

struct Scored {
  int resolution;
  size_t band_truth_hits, hidden_truth_hits;
  int band_texels;
  double band_width_world, tolerance;
};

// Each point's reference and tolerance, built from its own stages as a run builds them.
std::vector<Scored> score_points(const Plan& plan) {
  std::vector<Scored> out;
  for (const Point& p : plan.points) {
    const auto scene = build_scene_stage(p);
    const auto truth = build_truth_stage(*scene, p, p.frames.at(0).eye, nullptr);
    const auto reference = build_reference_stage(*scene, *truth, p);
    out.push_back({p.settings.impostor.resolution, reference->band_truth_hits,
                   reference->hidden_truth_hits, reference->band_texels,
                   reference->options.band_width, hit_tolerance_world(p, *reference)});
  }
  return out;
}

Descriptor descriptor() {
  return read_descriptor(std::string(OCCAM_TEST_DATA) + "/reference_resolution.toml");
}

TEST(ReferenceResolution, BandAndToleranceInWorldUnitsAreTheSameAtEveryResolution) {
  const Plan plan = make_plan(descriptor());
  ASSERT_EQ(plan.points.size(), 3u);
  EXPECT_EQ(plan.stages[StageId::kReference], 1u);  // one reference serves the three resolutions
  const std::vector<Scored> s = score_points(plan);
  EXPECT_GT(s[0].band_truth_hits, 20u);
  for (const Scored& x : s) {
    EXPECT_EQ(x.band_truth_hits, s[0].band_truth_hits) << x.resolution;
    EXPECT_EQ(x.hidden_truth_hits, s[0].hidden_truth_hits) << x.resolution;
    EXPECT_EQ(x.band_texels, s[0].band_texels) << x.resolution;
    EXPECT_EQ(x.tolerance, s[0].tolerance) << x.resolution;
  }
  EXPECT_GT(s[0].tolerance, 0.0);
}

TEST(ReferenceResolution, InTexelsBandAndToleranceFollowTheImpostorsResolution) {
  Descriptor d = descriptor();
  apply_override(d, "metrics.band_unit", std::string("texels"), {"test"});
  apply_override(d, "metrics.band_width", 2.0, {"test"});
  apply_override(d, "metrics.hit_tolerance_unit", std::string("texels"), {"test"});
  apply_override(d, "metrics.hit_tolerance", 2.0, {"test"});
  const Plan plan = make_plan(d);
  EXPECT_EQ(plan.stages[StageId::kReference], 3u);
  const std::vector<Scored> s = score_points(plan);
  for (size_t i = 0; i < s.size(); ++i) {
    // 2 impostor texels: 8, 4 and 2 texels of the 512² reference.
    EXPECT_EQ(s[i].band_texels, 2 * 512 / s[i].resolution) << s[i].resolution;
    if (i == 0) continue;
    EXPECT_LT(s[i].band_truth_hits, s[i - 1].band_truth_hits) << s[i].resolution;
    EXPECT_NEAR(s[i].tolerance, 0.5 * s[i - 1].tolerance, 1e-6 * s[i - 1].tolerance);
    EXPECT_NEAR(s[i].band_width_world, 0.5 * s[i - 1].band_width_world,
                1e-6 * s[i - 1].band_width_world);
  }
}

}  // namespace
}  // namespace occam
