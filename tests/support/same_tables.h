#pragma once
// A rerun reproduces a run: results.jsonl and frames.jsonl agree row by row in every column
// that does not measure time (experiment/result_table.h, timing_columns).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiment/result_table.h"
#include "experiment/runner.h"

namespace occam::testing {

inline std::vector<nlohmann::json> deterministic_rows(const std::filesystem::path& file) {
  std::vector<nlohmann::json> rows;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    nlohmann::json row = nlohmann::json::parse(line);
    for (const std::string& column : timing_columns()) row.erase(column);
    rows.push_back(std::move(row));
  }
  return rows;
}

inline void expect_same_tables(const std::filesystem::path& first, const RunSummary& rerun) {
  ASSERT_EQ(rerun.failed, 0u);
  for (const char* table : {"results.jsonl", "frames.jsonl"}) {
    const auto a = deterministic_rows(first / table), b = deterministic_rows(rerun.dir / table);
    ASSERT_FALSE(a.empty()) << table;
    ASSERT_EQ(a.size(), b.size()) << table;
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << table << " row " << i;
  }
}

}  // namespace occam::testing
