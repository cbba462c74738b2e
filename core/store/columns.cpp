#include "store/columns.h"

#include <algorithm>

#include "util/name_table.h"

namespace occam {

namespace {

constexpr NameTable<ColumnKind, 5> kColumnKindNames = {{{ColumnKind::kRecord, "record"},
                                                        {ColumnKind::kParameter, "parameter"},
                                                        {ColumnKind::kMetric, "metric"},
                                                        {ColumnKind::kTiming, "timing"},
                                                        {ColumnKind::kProvenance, "provenance"}}};
static_assert(size_t(ColumnKind::kProvenance) + 1 == kColumnKindNames.size(),
              "a column kind without a name");

}  // namespace

const char* column_kind_name(ColumnKind kind) {
  return name_in(kColumnKindNames, kind).data();  // string literals: NUL-terminated
}

std::string parameter_column(std::string_view key) {
  return kParameterColumns.prefix + std::string(key);
}

bool is_parameter_column(std::string_view name) {
  return name.starts_with(kParameterColumns.prefix);
}

std::string_view parameter_key(std::string_view name) {
  return is_parameter_column(name) ? name.substr(std::string_view(kParameterColumns.prefix).size())
                                   : name;
}

std::optional<Column> find_column(std::string_view name) {
  for (const Column& c : kNamedColumns)
    if (name == c.name) return c;
  for (const ColumnFamily& f : kColumnFamilies)
    if (name.starts_with(f.prefix) && name.size() > std::string_view(f.prefix).size())
      return Column{f.prefix, f.unit, f.kind};
  return std::nullopt;
}

std::vector<std::string> results_header(const std::set<std::string>& parameters,
                                        const std::set<std::string>& values) {
  std::vector<std::string> header = {column::kPoint.name, column::kStatus.name};
  header.insert(header.end(), parameters.begin(), parameters.end());
  header.insert(header.end(), values.begin(), values.end());
  header.push_back(column::kError.name);
  return header;
}

std::vector<std::string> frames_header(const std::set<std::string>& columns) {
  std::vector<std::string> header = {column::kPoint.name, column::kMetricsFrame.name,
                                     column::kMetricsEyeAngleDeg.name,
                                     column::kMetricsEyeDistanceRatio.name};
  for (const std::string& c : columns)
    if (std::find(header.begin(), header.end(), c) == header.end()) header.push_back(c);
  return header;
}

}  // namespace occam
