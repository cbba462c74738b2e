#pragma once
// What the precision table says, as text: per stiff axis, which cameras go over the float32
// budget, by how much, why, and what fixes it (docs/precision.md's commentary, generated with
// the table so the two never disagree).
#include <string>
#include <vector>

#include "precision/precision_report.h"

namespace occam {

std::string precision_findings(const std::vector<PrecisionRow>& rows);

// Every quantity of the row within Float32Budget, and the camera built.
bool float32_enough(const PrecisionRow& row);
// The row's worst pixel lies on the default graph's split seam, and its p99 is within budget.
bool on_graph_seam(const PrecisionRow& row);
// The axis a row is reported under: its own, or "seam".
std::string finding_axis(const PrecisionRow& row);

}  // namespace occam
