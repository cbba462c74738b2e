#include "experiment/result_table.h"

#include <fstream>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"

namespace occam {
namespace {

nlohmann::json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return nullptr;
  }
}

std::string csv_cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  if (s.find_first_of(",\"\n") != std::string::npos) {
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  return s;
}

// Scalar fields of a metrics file, flattened: metrics.coverage, capture.capture_ms, ...
void flatten(const nlohmann::json& j, const std::string& prefix, nlohmann::json& row) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object())
      flatten(*it, key, row);
    else
      row[key] = *it;
  }
}

}  // namespace

void write_result_tables(const std::filesystem::path& dir, const Plan& plan) {
  std::vector<nlohmann::json> rows;
  std::set<std::string> param_keys, value_keys;
  for (const Point& p : plan.points) {
    nlohmann::json row = {{"point", p.id}};
    const nlohmann::json params = nlohmann::json::parse(p.canonical);  // outlives the loop over it
    for (const auto& [k, v] : params.items()) {
      row["param." + k] = v;
      param_keys.insert("param." + k);
    }
    const nlohmann::json metrics = read_json(dir / p.id / "metrics.json");
    const nlohmann::json error = read_json(dir / p.id / "error.json");
    row["status"] = !metrics.is_null() ? "ok" : !error.is_null() ? "failed" : "missing";
    if (!error.is_null()) row["error"] = error.value("error", "");
    if (!metrics.is_null()) {
      nlohmann::json flat;
      flatten(metrics, "", flat);
      for (auto it = flat.begin(); it != flat.end(); ++it) {
        if (it.key() == "point" || it.key() == "code_version" || it->is_array()) continue;
        row[it.key()] = *it;
        value_keys.insert(it.key());
      }
    }
    rows.push_back(std::move(row));
  }
  std::vector<std::string> columns = {"point", "status"};
  columns.insert(columns.end(), param_keys.begin(), param_keys.end());
  columns.insert(columns.end(), value_keys.begin(), value_keys.end());
  columns.push_back("error");
  std::string csv, jsonl;
  for (size_t c = 0; c < columns.size(); ++c) csv += (c ? "," : "") + columns[c];
  csv += "\n";
  for (const nlohmann::json& row : rows) {
    for (size_t c = 0; c < columns.size(); ++c)
      csv +=
          (c ? "," : "") + csv_cell(row.contains(columns[c]) ? row[columns[c]] : nlohmann::json());
    csv += "\n";
    jsonl += row.dump() + "\n";
  }
  write_text_atomically(dir / "results.csv", csv);
  write_text_atomically(dir / "results.jsonl", jsonl);
}

}  // namespace occam
