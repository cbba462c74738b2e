// The capture budgets section (core/experiment/report/budget_report.h): policies whose points the
// results table gives the same values are named in words, policies that differ are not.
#include "experiment/report/budget_report.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "store/columns.h"

namespace occam {
namespace {

nlohmann::json point(const std::string& camera, const std::string& policy, double coverage) {
  nlohmann::json row;
  row[column::kPoint.name] = camera + "-" + policy;
  row[parameter_column("impostor.camera")] = camera;
  row[parameter_column("scene.object")] = "procedural:two_spheres";
  row[parameter_column("scene.motion.kind")] = "rigid";
  row[column::kBudgetPolicy.name] = policy;
  row[column::kBudgetFrames.name] = 6;
  row[column::kMetricsCoverage.name] = coverage;
  row[column::kMetricsBandCoverage.name] = 0.5;
  row[column::kMetricsPositionErrorAllMean.name] = 0.01;
  return row;
}

TEST(BudgetReport, NamesPoliciesTheResultsTableCannotTellApart) {
  const std::vector<nlohmann::json> rows = {
      point("pinhole", "once", 0.9), point("pinhole", "every_frame", 0.9),
      point("spoc", "once", 0.8), point("spoc", "every_frame", 0.7)};
  const std::string md = budget_section(rows, "/nonexistent");
  EXPECT_NE(md.find("- pinhole on procedural:two_spheres, rigid motion: the 2 policies (once; "
                    "every_frame) give the same coverage, band coverage and position error in the "
                    "results table (90.00%, band 50.00%, pos. err 0.0100)"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("- spoc on"), std::string::npos) << md;
}

TEST(BudgetReport, SaysNothingOfPoliciesThatDiffer) {
  const std::string md =
      budget_section({point("spoc", "once", 0.8), point("spoc", "every_frame", 0.7)}, "/x");
  EXPECT_EQ(md.find("Identical values"), std::string::npos) << md;
}

}  // namespace
}  // namespace occam
