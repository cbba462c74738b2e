#pragma once
// Typed, located parameters. A camera or method declares a ParamTable; what a descriptor or the
// command line gives is a ParamSet; ParamTable::resolve checks one against the other and fills
// in defaults, so every bad value is reported with where it came from and what was expected.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

#include "util/error.h"

namespace occam {

enum class ParamType { kBool, kInt, kFloat, kString, kVec3 };
const char* type_name(ParamType type);

using ParamValue = std::variant<bool, int64_t, double, std::string, glm::dvec3>;
// As JSON text: strings quoted and escaped, vec3 as [x,y,z]. Messages and result files share it.
std::string to_string(const ParamValue& value);
// As to_string, but a string is its bare text: for attributes that are not JSON (EXR headers).
std::string to_text(const ParamValue& value);
// A number key's value as a double: one written as an integer ("eta = 1") may be held as one.
double number_of(const ParamValue& value);

struct ParamSpec {
  std::string name;
  ParamType type;
  ParamValue default_value;
  std::string doc;
  // Numeric range, inclusive unless the matching *_open flag is set. Ignored for other types.
  double min = -1e300, max = 1e300;
  bool min_open = false, max_open = false;
  std::vector<std::string> choices;  // kString: allowed values; empty means any

  std::string expected() const;  // "a number in (0, 180)", "one of linear, bump", ...
};

class ParamTable {
 public:
  ParamTable() = default;
  explicit ParamTable(std::vector<ParamSpec> specs) : specs_(std::move(specs)) {}
  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& name) const;
  std::vector<std::string> names() const;  // the specs' names, in order

 private:
  std::vector<ParamSpec> specs_;
};

struct LocatedValue {
  ParamValue value;
  SourceLocation where;
};

// What a user gave, key by key, each with its location.
class ParamSet {
 public:
  ParamSet() = default;
  explicit ParamSet(SourceLocation origin) : origin_(std::move(origin)) {}
  void set(const std::string& key, ParamValue value, SourceLocation where = {});
  const std::map<std::string, LocatedValue>& values() const { return values_; }
  const SourceLocation& origin() const { return origin_; }  // where the set itself came from
  bool contains(const std::string& key) const { return values_.count(key) != 0; }

 private:
  SourceLocation origin_;
  std::map<std::string, LocatedValue> values_;
};

// A complete, checked set of values for one table.
class ResolvedParams {
 public:
  bool get_bool(const std::string& name) const;
  int64_t get_int(const std::string& name) const;
  double get_float(const std::string& name) const;
  const std::string& get_string(const std::string& name) const;
  glm::dvec3 get_vec3(const std::string& name) const;
  // Location of a value (its key in the descriptor, or the set's origin for defaults), for
  // errors that involve several parameters.
  const SourceLocation& where(const std::string& name) const;
  bool given(const std::string& name) const;  // false when the default was taken
  const std::map<std::string, LocatedValue>& values() const { return values_; }

  // Throws an Error located at `name` explaining `problem`.
  [[noreturn]] void fail(const std::string& name, const std::string& problem) const;

 private:
  friend ResolvedParams resolve(const ParamTable&, const ParamSet&, const std::string&);
  const LocatedValue& at(const std::string& name) const;
  std::string context_;
  std::map<std::string, LocatedValue> values_;
  std::map<std::string, bool> given_;
};

// Checks `given` against `table`: unknown keys, wrong types and values out of range are errors at
// their location. `context` names the owner in messages ("camera 'pinhole'").
ResolvedParams resolve(const ParamTable& table, const ParamSet& given, const std::string& context);

}  // namespace occam
