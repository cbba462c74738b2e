// The sampled precision sweep's claims (docs/precision.md, core/precision/sampled_sweep.h), on a
// smaller sample than the page's: no NaN or Inf anywhere, float32 within budget in every band no
// named limit covers, each limit real, and float and double imaging a seam's neighbourhood
// through the same frustum.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <string>

#include "cameras/registry.h"
#include "precision/precision_report.h"
#include "precision/sample_points.h"
#include "precision/sampled_sweep.h"
#include "precision/stiff_cases.h"

namespace occam {
namespace {

const std::vector<SweepBand>& sweep() {
  static const std::vector<SweepBand> bands = [] {
    SweepOptions options;
    options.parameter_sets = 24;
    options.points = 120;
    return measure_sampled_sweep(options);
  }();
  return bands;
}

std::string name(const SweepBand& b) {
  return b.camera + "/" + b.parameter_set + " " + b.region + " " + b.band;
}

TEST(PrecisionSweep, NoBandGivesNaNOrInf) {
  ASSERT_FALSE(sweep().empty());
  for (const SweepBand& b : sweep()) EXPECT_EQ(b.non_finite, 0u) << name(b);
}

TEST(PrecisionSweep, EveryCameraIsSampledInEveryRegionItHas) {
  for (const CameraEntry& e : camera_registry()) {
    size_t view = 0;
    for (const SweepBand& b : sweep())
      if (b.camera == e.name && b.region.rfind("view", 0) == 0) view += b.placements;
    EXPECT_GT(view, 0u) << e.name;
  }
  for (const char* region :
       {kNearEye, kPole, kPoleThresholds, kSeam, kSeamResolutions, kPlane, kOffset})
    EXPECT_TRUE(std::any_of(sweep().begin(), sweep().end(), [&](const SweepBand& b) {
      return b.region == region && b.points > 0;
    })) << region;
}

TEST(PrecisionSweep, Float32IsWithinBudgetWhereNoLimitIsNamed) {
  std::set<std::string> checked;
  for (const SweepBand& b : sweep()) {
    if (!sweep_limit(b, sweep()).empty()) continue;
    checked.insert(b.camera);
    EXPECT_EQ(b.over, 0u) << name(b) << ": " << b.over << " of " << b.placements
                          << " placements over budget (pixel p99 " << b.pixel.p99 << ", depth max "
                          << b.depth.max << ", position max " << b.position.max << ")";
  }
  // Every camera has bands no limit excuses.
  for (const CameraEntry& e : camera_registry())
    EXPECT_TRUE(checked.count(std::string(e.name))) << e.name;
}

TEST(PrecisionSweep, TheNamedLimitsAreReal) {
  // Each limit goes over budget somewhere in the sample, or its text is stale. (Rare ones, met
  // in few placements, are left to the page's full sample.)
  for (const auto& [limit, cause] : sweep_limits()) {
    if (limit.find("(rare)") != std::string::npos) continue;
    SCOPED_TRACE(limit);
    EXPECT_TRUE(std::any_of(sweep().begin(), sweep().end(), [&](const SweepBand& b) {
      return b.over > 0 && sweep_limit(b, sweep()) == limit;
    }));
  }
}

TEST(PrecisionSweep, APoleThresholdOutTheLinearSpocIsWithinBudget) {
  // The pole threshold |D| rho / budget is where the linear profile's jump meets the budget: ten
  // thresholds out it is well within it at p99, one threshold in it is not.
  size_t cameras = 0;
  for (const SweepBand& b : sweep()) {
    if (b.region != kPoleThresholds || b.points == 0) continue;
    if (b.band == "10") {
      ++cameras;
      EXPECT_LE(b.pixel.p99, Float32Budget::kPixel) << name(b);
    }
  }
  EXPECT_GT(cameras, 0u);
}

// Points 1e-4 px from the seams of every camera built of several projective pieces, placed as
// the precision table places it (256 px, 3 radii out: 1e-4 px is some ten float resolutions).
TEST(PrecisionSweep, FloatAndDoubleImageBesideASeamAlike) {
  size_t measured = 0;
  for (const CameraEntry& entry : camera_registry())
    for (const NamedParams& set : precision_parameter_sets(entry)) {
      const BoundingSphere sphere{glm::dvec3(0.0), 1.0};
      const ParamSet params = precision_placement(entry, sphere, 256, set.params);
      const auto cam_d = make_camera<double>(entry, params);
      const auto cam_f = make_camera<float>(entry, params);
      std::mt19937_64 rng(2024);
      const std::vector<Seam> seams = find_seams(*cam_d, 500, rng);
      if (seams.empty()) continue;
      for (double px : {1e-3, 1e-4}) {
        SCOPED_TRACE(std::string(entry.name) + "/" + set.name + " " + std::to_string(px));
        const FloatPrecision r = measure_float_precision(
            *cam_d, *cam_f, seam_points(*cam_d, seams, px, rng), precision_camera_position(sphere));
        measured += r.measured;
        EXPECT_LE(r.pixel.value, Float32Budget::kPixel);
        EXPECT_LE(r.depth.value, Float32Budget::kRelative);
        EXPECT_LE(r.position.value, Float32Budget::kRelative);
      }
    }
  EXPECT_GT(measured, 1000u);
}

}  // namespace
}  // namespace occam
