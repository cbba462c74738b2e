#pragma once
// plan.json: the point list of the last run or submission into a results folder, in plan order,
// with each point's parameters and stage keys. `occam status` and `occam merge` read the folder
// alone, and a descriptor run with --set overrides is only recoverable from here.
#include <filesystem>

#include "experiment/plan/plan.h"

namespace occam {

void write_plan_file(const std::filesystem::path& dir, const Plan& plan);

// The points as written: id, canonical parameters and stage keys (not the typed parameters).
// A missing or malformed file is an Error naming it.
Plan read_plan_file(const std::filesystem::path& dir);

}  // namespace occam
