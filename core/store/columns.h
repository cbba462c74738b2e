#pragma once
// The columns of results.csv and frames.csv: each column's name, unit and kind, and the order the
// tables put them in. The rows come from the points' files (core/experiment/run/result_table.cpp);
// columns.json beside the tables holds this schema, every named column and family with its unit
// and kind, and each table's header, for readers outside occam (experiments/plot_results.py,
// tests/cli/same_results.py).
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace occam {

enum class ColumnKind {
  kRecord,      // what the row is: point, status, error, how its times were taken
  kParameter,   // a descriptor key of the point, "param.<key>"
  kMetric,      // a measured value that depends only on the inputs
  kTiming,      // a measured time: depends on the machine's load, not on the inputs
  kProvenance,  // where and when the row was computed: differs from run to run
};

// "record", "parameter", "metric", "timing": as columns.json writes it.
const char* column_kind_name(ColumnKind kind);

struct Column {
  const char* name;
  const char* unit;
  ColumnKind kind;
  // A whole number of things (OCCAM_COUNT_COLUMN): the tables write it as an integer, and a
  // value that is not whole stops them.
  bool count = false;
};

// A column's key inside the JSON object it is flattened from (metrics.json, a point's
// "timing"): its name without the object's prefix, so writers and the tables' readers spell it
// once. A column of another prefix fails to compile.
consteval std::string_view key_in(const Column& column, std::string_view prefix) {
  const std::string_view name = column.name;
  if (!name.starts_with(prefix)) throw "the column is not of this prefix";
  return name.substr(prefix.size());
}

namespace column {
#define OCCAM_COLUMN(constant, name, unit, kind) \
  inline constexpr Column constant{name, unit, ColumnKind::kind};
#define OCCAM_COUNT_COLUMN(constant, name, unit, kind) \
  inline constexpr Column constant{name, unit, ColumnKind::kind, true};
#include "store/column_list.h"
#undef OCCAM_COLUMN
#undef OCCAM_COUNT_COLUMN
}  // namespace column

// Every named column, in the order of store/column_list.h.
inline constexpr Column kNamedColumns[] = {
#define OCCAM_COLUMN(constant, name, unit, kind) column::constant,
#define OCCAM_COUNT_COLUMN(constant, name, unit, kind) column::constant,
#include "store/column_list.h"
#undef OCCAM_COLUMN
#undef OCCAM_COUNT_COLUMN
};

// Families of columns named by a prefix: "param.<key>" for each descriptor key of a point (its
// unit in the key's documentation: core/experiment/spec/schema.cpp, or the camera's table, `occam
// cameras describe`), "reference.camera_params.<key>" for each parameter of the reference camera
// (core/experiment/run/runner.cpp, reference_json).
struct ColumnFamily {
  const char* prefix;
  const char* unit;
  ColumnKind kind;
};
inline constexpr ColumnFamily kParameterColumns{"param.", "", ColumnKind::kParameter};
inline constexpr ColumnFamily kReferenceCameraColumns{"reference.camera_params.", "",
                                                      ColumnKind::kMetric};
inline constexpr ColumnFamily kColumnFamilies[] = {kParameterColumns, kReferenceCameraColumns};

// "param.scene.object" for the descriptor key "scene.object".
std::string parameter_column(std::string_view key);
bool is_parameter_column(std::string_view name);
// "scene.object" for "param.scene.object"; the name itself when it is no parameter column.
std::string_view parameter_key(std::string_view name);

// The column `name` is, named or of a family (whose column carries the family's prefix as its
// name); none when the schema has no such column.
std::optional<Column> find_column(std::string_view name);

// results.csv's header: point, status, the parameter columns, the value columns (both sorted by
// name), error.
std::vector<std::string> results_header(const std::set<std::string>& parameters,
                                        const std::set<std::string>& values);

// frames.csv's header: point, frame, eye angle and eye distance ratio first, then every other
// of `columns` sorted by name.
std::vector<std::string> frames_header(const std::set<std::string>& columns);

}  // namespace occam
