#pragma once
// results.csv and results.jsonl: one row per point of the plan, in plan order, rebuilt from the
// points' own files so that a resumed sweep ends with the same table as an uninterrupted one;
// frames.csv and frames.jsonl the same per frame; columns.json their columns (store/columns.h).
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/plan/plan.h"

namespace occam {

// Throws an Error naming the point's metrics.json when it holds a field that is no column of
// store/column_list.h, before any table is written.
void write_result_tables(const std::filesystem::path& dir, const Plan& plan);

// One point's row of results.jsonl (its parameters `params`, its status, and its metrics.json
// flattened) and its frames' rows; the same Error as write_result_tables for an unknown field.
struct ResultRow {
  nlohmann::json row;
  std::vector<nlohmann::json> frames;
};
ResultRow read_result_row(const std::filesystem::path& dir, const std::string& id,
                          const nlohmann::json& params);

}  // namespace occam
