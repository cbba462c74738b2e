#pragma once
// results.csv and results.jsonl: one row per point of the plan, in plan order, rebuilt from the
// points' own files so that a resumed sweep ends with the same table as an uninterrupted one.
#include <filesystem>
#include <string>
#include <vector>

#include "experiment/plan.h"

namespace occam {

// Columns whose values depend on the machine's load, not on the inputs.
const std::vector<std::string>& timing_columns();

void write_result_tables(const std::filesystem::path& dir, const Plan& plan);

}  // namespace occam
