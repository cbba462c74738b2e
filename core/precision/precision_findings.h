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
// The row's camera is built of several projective pieces, its worst pixel lies on the image's
// middle column (the default graph's split seam), and its p99 is within budget.
bool on_piece_seam(const PrecisionRow& row);
// The row's worst pixel lies within a pixel of its camera's pole, and its p99 is within budget: a
// point of its sample fell inside the pole threshold.
bool beside_pole(const PrecisionRow& row);
// The axis a row is reported under: its own, "seam" or "pole".
std::string finding_axis(const PrecisionRow& row);

}  // namespace occam
