#include "experiment/result_table.h"

#include <algorithm>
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

// One table as CSV and JSON lines: `columns` first, then every other key of the rows, sorted.
void write_table(const std::filesystem::path& csv_path, const std::filesystem::path& jsonl_path,
                 std::vector<std::string> columns, const std::set<std::string>& more,
                 const std::vector<nlohmann::json>& rows) {
  for (const std::string& key : more)
    if (std::find(columns.begin(), columns.end(), key) == columns.end()) columns.push_back(key);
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
  write_text_atomically(csv_path, csv);
  write_text_atomically(jsonl_path, jsonl);
}

// frames.csv, frames.jsonl: one row per frame of each eye path, with its point's parameters.
void write_frame_tables(const std::filesystem::path& dir, const std::vector<nlohmann::json>& rows,
                        const std::vector<nlohmann::json>& frame_lists) {
  std::vector<nlohmann::json> frames;
  std::set<std::string> keys;
  for (size_t i = 0; i < rows.size(); ++i)
    for (const nlohmann::json& f : frame_lists[i]) {
      nlohmann::json row = {{"point", rows[i]["point"]}};
      for (auto it = rows[i].begin(); it != rows[i].end(); ++it)
        if (it.key().rfind("param.", 0) == 0) row[it.key()] = *it;
      nlohmann::json flat;
      flatten(f, "metrics", flat);
      for (auto it = flat.begin(); it != flat.end(); ++it) row[it.key()] = *it;
      for (auto it = row.begin(); it != row.end(); ++it) keys.insert(it.key());
      frames.push_back(std::move(row));
    }
  if (frames.empty()) return;
  write_table(dir / "frames.csv", dir / "frames.jsonl",
              {"point", "metrics.frame", "metrics.eye_angle_deg", "metrics.eye_distance_ratio"},
              keys, frames);
}

}  // namespace

const std::vector<std::string>& timing_columns() {
  static const std::vector<std::string> columns = {
      "metrics.time_ms",          "metrics.ns_per_ray",     "capture.capture_ms",
      "capture.capture_wall_ms",  "capture.subdivide_ms",   "metrics.capture_ms",
      "metrics.exact_bvh_ms",     "metrics.exact_trace_ms", "budget.capture_ms_per_frame",
      "budget.exact_ms_per_frame"};  // the last five: per frame (frames.csv) and per policy
  return columns;
}

void write_result_tables(const std::filesystem::path& dir, const Plan& plan) {
  std::vector<nlohmann::json> rows, frame_lists;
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
    frame_lists.push_back(!metrics.is_null() && metrics.contains("frames")
                              ? metrics["frames"]
                              : nlohmann::json::array());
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
  write_table(dir / "results.csv", dir / "results.jsonl", columns, {}, rows);
  write_frame_tables(dir, rows, frame_lists);
}

}  // namespace occam
