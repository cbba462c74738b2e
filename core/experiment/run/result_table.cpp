#include "experiment/run/result_table.h"

#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "experiment/plan/key_rules.h"
#include "io/atomic_file.h"
#include "store/columns.h"
#include "store/store_layout.h"
#include "util/error.h"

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

// A field of a point's file as its column holds it. A field without a column would reach the
// tables with no unit or kind; a count is written as an integer (a file may hold 89.0), and one
// that is not whole is refused.
nlohmann::json column_value(const std::string& name, const nlohmann::json& value,
                            const std::filesystem::path& file) {
  const std::optional<Column> column = find_column(name);
  if (!column)
    throw Error(SourceLocation{file.string()},
                fmt::format("field '{}' is no column of the results schema; add it with its unit "
                            "and kind to core/store/column_list.h",
                            name));
  if (!column->count || !value.is_number_float()) return value;
  const double v = value.get<double>();
  if (!(v >= 0.0 && v < 0x1p63 && v == std::floor(v)))
    throw Error(SourceLocation{file.string()},
                fmt::format("field '{}' is {}; expected a count of {}, a whole number", name,
                            value.dump(), column->unit));
  return int64_t(v);
}

// One table as CSV and JSON lines, in the order of `columns`; returns its header for
// columns.json, each column with its unit and kind.
nlohmann::json write_table(const std::filesystem::path& csv_path,
                           const std::filesystem::path& jsonl_path,
                           const std::vector<std::string>& columns,
                           const std::vector<nlohmann::json>& rows) {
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
  nlohmann::json described = nlohmann::json::array();
  for (const std::string& name : columns) {
    const Column c = *find_column(name);  // every row's field was required to be one
    described.push_back({{"name", name}, {"unit", c.unit}, {"kind", column_kind_name(c.kind)}});
    if (c.count) described.back()["count"] = true;
  }
  return described;
}

// frames.csv, frames.jsonl: one row per frame of each eye path, with its point's parameters;
// `frame_lists[i]` holds the flattened frames of the point of `rows[i]`. Returns their entry of
// columns.json, null without frames.
nlohmann::json write_frame_tables(const std::filesystem::path& dir,
                                  const std::vector<nlohmann::json>& rows,
                                  const std::vector<std::vector<nlohmann::json>>& frame_lists) {
  std::vector<nlohmann::json> frames;
  std::set<std::string> keys;
  for (size_t i = 0; i < rows.size(); ++i)
    for (const nlohmann::json& flat : frame_lists[i]) {
      nlohmann::json row = {{column::kPoint.name, rows[i][column::kPoint.name]}};
      for (auto it = rows[i].begin(); it != rows[i].end(); ++it)
        if (is_parameter_column(it.key())) row[it.key()] = *it;
      for (auto it = flat.begin(); it != flat.end(); ++it) row[it.key()] = *it;
      for (auto it = row.begin(); it != row.end(); ++it) keys.insert(it.key());
      frames.push_back(std::move(row));
    }
  if (frames.empty()) return nullptr;
  return write_table(dir / store::kFramesCsv, dir / store::kFramesJsonl, frames_header(keys),
                     frames);
}

// columns.json without the tables' headers ("tables"): the schema version, every named column
// and every family of columns with its unit and kind.
nlohmann::json schema_json() {
  const auto described = [](const char* unit, ColumnKind kind) {
    return nlohmann::json{{"unit", unit}, {"kind", column_kind_name(kind)}};
  };
  nlohmann::json named, families;
  for (const Column& c : kNamedColumns) {
    named[c.name] = described(c.unit, c.kind);
    if (c.count) named[c.name]["count"] = true;
  }
  for (const ColumnFamily& f : kColumnFamilies) families[f.prefix] = described(f.unit, f.kind);
  nlohmann::json not_scene = not_scene_keys();
  return {{store::kSchemaVersionKey, store::kSchemaVersion},
          {"columns", std::move(named)},
          {"families", std::move(families)},
          {"not_scene_keys", std::move(not_scene)}};
}

}  // namespace

ResultRow read_result_row(const std::filesystem::path& dir, const std::string& id,
                          const nlohmann::json& params) {
  ResultRow r;
  nlohmann::json& row = r.row;
  row[column::kPoint.name] = id;
  for (const auto& [k, v] : params.items()) row[parameter_column(k)] = v;
  const std::filesystem::path metrics_file = store::point_dir(dir, id) / store::kMetricsFile;
  const nlohmann::json metrics = read_json(metrics_file);
  const nlohmann::json error = read_json(store::point_dir(dir, id) / store::kErrorFile);
  row[column::kStatus.name] = !metrics.is_null() ? store::kStatusOk
                              : !error.is_null() ? store::kStatusFailed
                                                 : store::kStatusMissing;
  if (!error.is_null()) row[column::kError.name] = error.value("error", "");
  if (metrics.is_null()) return r;
  if (metrics.contains("frames"))
    for (const nlohmann::json& frame : metrics["frames"]) {
      nlohmann::json flat;
      flatten(frame, "metrics", flat);  // as frames.csv names them
      for (auto it = flat.begin(); it != flat.end(); ++it)
        *it = column_value(it.key(), *it, metrics_file);
      r.frames.push_back(std::move(flat));
    }
  nlohmann::json flat;
  flatten(metrics, "", flat);
  for (auto it = flat.begin(); it != flat.end(); ++it) {
    if (it.key() == "point" || it.key() == "code_version" || it->is_array()) continue;
    row[it.key()] = column_value(it.key(), *it, metrics_file);
  }
  // The one array of a point that is a column: its warnings, each a message.
  if (const auto w = metrics.find(column::kWarnings.name); w != metrics.end())
    row[column::kWarnings.name] = *w;
  return r;
}

void write_result_tables(const std::filesystem::path& dir, const Plan& plan) {
  std::vector<nlohmann::json> rows;
  std::vector<std::vector<nlohmann::json>> frame_lists;
  std::set<std::string> param_keys, value_keys;
  for (const Point& p : plan.points) {
    const nlohmann::json params = nlohmann::json::parse(p.canonical);
    ResultRow r = read_result_row(dir, p.id, params);
    for (const auto& [k, v] : params.items()) param_keys.insert(parameter_column(k));
    for (auto it = r.row.begin(); it != r.row.end(); ++it)
      if (!is_parameter_column(it.key()) && it.key() != column::kPoint.name &&
          it.key() != column::kStatus.name && it.key() != column::kError.name)
        value_keys.insert(it.key());
    rows.push_back(std::move(r.row));
    frame_lists.push_back(std::move(r.frames));
  }
  nlohmann::json columns = schema_json();
  nlohmann::json& tables = columns["tables"];
  tables[store::kResultsCsv] = write_table(dir / store::kResultsCsv, dir / store::kResultsJsonl,
                                           results_header(param_keys, value_keys), rows);
  if (nlohmann::json frames = write_frame_tables(dir, rows, frame_lists); !frames.is_null())
    tables[store::kFramesCsv] = std::move(frames);
  write_text_atomically(dir / store::kColumnsFile, columns.dump(1) + "\n");
}

}  // namespace occam
