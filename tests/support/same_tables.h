#pragma once
// A rerun reproduces a run: results.jsonl and frames.jsonl agree row by row in every column
// that does not measure time or say where and when the row was computed (ColumnKind::kTiming,
// kProvenance, store/columns.h).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "experiment/run/runner.h"
#include "store/columns.h"
#include "store/store_layout.h"

namespace occam::testing {

inline std::vector<nlohmann::json> deterministic_rows(const std::filesystem::path& file) {
  std::vector<nlohmann::json> rows;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    const nlohmann::json row = nlohmann::json::parse(line);
    nlohmann::json kept;
    for (auto it = row.begin(); it != row.end(); ++it) {
      const std::optional<Column> column = find_column(it.key());
      EXPECT_TRUE(column) << it.key() << " of " << file;
      if (column && column->kind != ColumnKind::kTiming && column->kind != ColumnKind::kProvenance)
        kept[it.key()] = *it;
    }
    rows.push_back(std::move(kept));
  }
  return rows;
}

inline void expect_same_tables(const std::filesystem::path& first, const RunSummary& rerun) {
  ASSERT_EQ(rerun.failed, 0u);
  for (const char* table : {store::kResultsJsonl, store::kFramesJsonl}) {
    const auto a = deterministic_rows(first / table), b = deterministic_rows(rerun.dir / table);
    ASSERT_FALSE(a.empty()) << table;
    ASSERT_EQ(a.size(), b.size()) << table;
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << table << " row " << i;
  }
}

}  // namespace occam::testing
