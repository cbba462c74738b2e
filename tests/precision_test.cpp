// The precision table's claims, held as tests: no NaN or Inf on any stiff case of any camera,
// float32 within its budget in the regime occam runs in, and the failures the findings explain
// still failing (docs/precision.md, core/precision/precision_findings.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <set>
#include <string>

#include "precision/float_precision.h"
#include "precision/method_precision.h"
#include "precision/precision_findings.h"
#include "precision/stiff_cases.h"

namespace occam {
namespace {

// The table's own points (docs/precision.md), so test and table agree row for row.
const std::vector<PrecisionRow>& table() {
  static const std::vector<PrecisionRow> rows = measure_precision_table(20000, 12111);
  return rows;
}

// Cases where the findings say float32 fails, each for a cause they give
// (core/precision/precision_findings.cpp).
struct NamedFailure {
  const char* name;
  bool (*matches)(const PrecisionRow&);
};
const NamedFailure kNamedFailures[] = {
    {"near at 1e-2 or less, with the eye 3 from the origin",
     [](const PrecisionRow& r) { return r.axis == "depth range" && std::stod(r.value) < 0.05; }},
    {"1e4 or more from the origin without rebasing",
     [](const PrecisionRow& r) { return r.axis == "offset, not rebased" && r.value != "100"; }},
    {"the linear SPOC's discontinuity at its pole",
     [](const PrecisionRow& r) {
       return r.axis == "beside the pole (px)" && r.parameter_set != "bump";
     }},
};

bool known_failure(const PrecisionRow& r) {
  return std::any_of(std::begin(kNamedFailures), std::end(kNamedFailures),
                     [&](const NamedFailure& f) { return f.matches(r); });
}

// The regime occam's own runs are in: objects rebased to the origin, near at 1e-3 bounding radii
// or more. Outside it are the known failures, objects left off the origin, a far plane 1e6 out
// under an orthographic axis (CameraCaps::orthographic_axis), speed jumps at a graph's planes and
// its split seam.
bool in_occams_regime(const PrecisionRow& r) {
  if (known_failure(r) || r.axis == "offset, not rebased" || finding_axis(r) == "seam" ||
      finding_axis(r) == "pole")
    return false;
  if (r.axis == "depth range" && r.orthographic_axis) return false;
  return !(r.axis == "beside a plane (depth)" && over_budget(r.result, r.width) == "speed");
}

TEST(PrecisionTable, NoCaseGivesNaNOrInf) {
  ASSERT_FALSE(table().empty());
  for (const PrecisionRow& r : table())
    EXPECT_EQ(r.result.non_finite, 0u)
        << r.camera << "/" << r.parameter_set << " " << r.axis << " " << r.value;
}

TEST(PrecisionTable, EveryCameraAndAxisIsMeasured) {
  std::set<std::string> cameras, axes;
  for (const PrecisionRow& r : table()) {
    cameras.insert(r.camera);
    axes.insert(r.axis);
    if (r.refused.empty()) {
      EXPECT_GE(r.result.measured, r.result.samples / 2) << r.axis;
    }
  }
  for (const CameraEntry& e : camera_registry()) EXPECT_TRUE(cameras.count(std::string(e.name)));
  for (const char* axis : {"depth range", "scale", "offset, not rebased", "grazing (rad)",
                           "resolution", "beside a plane (depth)", "beside the pole (px)"})
    EXPECT_TRUE(axes.count(axis)) << axis;
}

TEST(PrecisionTable, Float32IsWithinBudgetWhereTheFindingsSaySo) {
  size_t checked = 0;
  for (const PrecisionRow& r : table()) {
    if (!in_occams_regime(r)) continue;
    ++checked;
    EXPECT_TRUE(float32_enough(r))
        << r.camera << "/" << r.parameter_set << " " << r.axis << " " << r.value
        << ": over budget in " << over_budget(r.result, r.width) << r.refused;
  }
  EXPECT_GE(checked, table().size() / 2);
}

TEST(PrecisionTable, TheNamedFailuresAreReal) {
  // The failures the findings explain must still fail, or the table's text is stale; and each
  // must name rows the table has, or a renamed axis or value would leave it checking nothing.
  for (const NamedFailure& failure : kNamedFailures) {
    SCOPED_TRACE(failure.name);
    size_t rows = 0;
    for (const PrecisionRow& r : table()) {
      if (!failure.matches(r)) continue;
      ++rows;
      EXPECT_FALSE(float32_enough(r)) << r.camera << "/" << r.parameter_set << " " << r.axis << " "
                                      << r.value << " is within budget now";
    }
    EXPECT_GT(rows, 0u) << "no row of the table is this failure";
  }
}

TEST(FloatPrecision, MeasuresTheRoundingOfAPointFarFromTheOrigin) {
  // A pinhole 1e6 out: float32 world coordinates there are 1/16 apart, so points must move by
  // whole pixels; the measure has to see it (a measure that always read 0 would pass the rest).
  std::vector<PrecisionRow> far;
  for (const PrecisionRow& r : table())
    if (r.camera == "pinhole" && r.axis == "offset, not rebased" && r.value == "1e+06")
      far.push_back(r);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_GT(far[0].result.pixel_p99, 1.0);
  EXPECT_GT(far[0].result.position.value, 1e-3);
}

TEST(MethodPrecision, Float32CostsEveryMethodUnderAHundredthOfATexel) {
  // The method table's claims (docs/precision.md) on a smaller sweep: 64² impostors, occluded and
  // grazing rays, covering every camera and method. Grazing rays are ill-conditioned (any point
  // of a long stretch within the thickness is a valid hit): on them only finiteness and hit
  // agreement are held (dda on the split_bend graph goes over the position budget there).
  MethodTableOptions options;
  options.rays = 1000;
  options.resolutions = {64};
  options.grazing_angles = {1e-6};
  options.grazing_resolution = 64;
  const std::vector<MethodPrecisionRow> rows = measure_method_precision_table(options);
  std::set<std::string> cameras, methods;
  for (const MethodPrecisionRow& r : rows) {
    cameras.insert(r.camera);
    methods.insert(r.method);
    const std::string row = r.camera + "/" + r.parameter_set + " " + r.method + " " + r.axis;
    EXPECT_EQ(r.result.non_finite, 0u) << row;
    EXPECT_GT(r.result.hits_double, r.result.rays / 10) << row;
    if (r.axis != "grazing (rad)") {
      EXPECT_LE(r.result.position_p99, kMethodPositionBudgetTexels) << row;
    }
    EXPECT_LE(r.result.hit_disagreements, r.result.rays / 100) << row;
  }
  EXPECT_EQ(cameras.size(), camera_registry().size());
  for (const char* m : {"billboard", "linear_binary", "curve", "dda", "hierarchical"})
    EXPECT_TRUE(methods.count(m)) << m;
}

}  // namespace
}  // namespace occam
