#include "params/param.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "util/name_table.h"
#include "util/suggest.h"

namespace occam {

namespace {

constexpr NameTable<ParamType, 5> kParamTypeNames = {{{ParamType::kBool, "bool"},
                                                      {ParamType::kInt, "int"},
                                                      {ParamType::kFloat, "float"},
                                                      {ParamType::kString, "string"},
                                                      {ParamType::kVec3, "vec3"}}};
static_assert(size_t(ParamType::kVec3) + 1 == kParamTypeNames.size(), "a type without a name");

}  // namespace

const char* type_name(ParamType t) {
  return name_in(kParamTypeNames, t).data();  // string literals: NUL-terminated
}

double number_of(const ParamValue& value) {
  if (const auto* i = std::get_if<int64_t>(&value)) return double(*i);
  return std::get<double>(value);
}

std::string to_text(const ParamValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  return to_string(v);
}

namespace {

// `text` as a JSON string: quotes and backslashes escaped, and every control character too (a
// multi-line TOML string holds newlines, and JSON allows none raw).
std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("\\u{:04x}", static_cast<unsigned char>(c));
        else
          out += c;
    }
  }
  return out + "\"";
}

}  // namespace

std::string to_string(const ParamValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>)
          return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, int64_t>)
          return std::to_string(x);
        else if constexpr (std::is_same_v<T, double>)
          return fmt::format("{}", x);
        else if constexpr (std::is_same_v<T, std::string>)
          return json_string(x);
        else
          return fmt::format("[{},{},{}]", x.x, x.y, x.z);
      },
      v);
}

std::string ParamSpec::expected() const {
  auto range = [&] {
    const bool lo = min > -1e299, hi = max < 1e299;
    if (!lo && !hi) return std::string();
    return fmt::format(" in {}{}, {}{}", min_open ? "(" : "[", lo ? fmt::format("{}", min) : "-inf",
                       hi ? fmt::format("{}", max) : "inf", max_open ? ")" : "]");
  };
  switch (type) {
    case ParamType::kBool:
      return "true or false";
    case ParamType::kInt:
      return "an integer" + range();
    case ParamType::kFloat:
      return "a number" + range();
    case ParamType::kVec3:
      return "an array of 3 numbers";
    case ParamType::kString: {
      if (choices.empty()) return "a string";
      std::string s = "one of";
      for (size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : " ") + choices[i];
      return s;
    }
  }
  return "?";
}

std::vector<std::string> ParamTable::names() const {
  std::vector<std::string> names;
  for (const ParamSpec& s : specs_) names.push_back(s.name);
  return names;
}

const ParamSpec* ParamTable::find(const std::string& name) const {
  for (const ParamSpec& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

void ParamSet::set(const std::string& key, ParamValue value, SourceLocation where) {
  if (where.file.empty()) where = origin_;
  values_[key] = {std::move(value), std::move(where)};
}

namespace {

// Converts `v` to the spec's type where that is lossless (an integer where a float is wanted).
std::optional<ParamValue> coerce(const ParamSpec& spec, const ParamValue& v) {
  switch (spec.type) {
    case ParamType::kBool:
      if (std::holds_alternative<bool>(v)) return v;
      break;
    case ParamType::kInt:
      if (std::holds_alternative<int64_t>(v)) return v;
      break;
    case ParamType::kFloat:
      if (std::holds_alternative<double>(v)) return v;
      if (const auto* i = std::get_if<int64_t>(&v)) return double(*i);
      break;
    case ParamType::kString:
      if (std::holds_alternative<std::string>(v)) return v;
      break;
    case ParamType::kVec3:
      if (std::holds_alternative<glm::dvec3>(v)) return v;
      break;
  }
  return std::nullopt;
}

// A value as a message shows it: strings quoted and cut, 256.0 given for an integer as "256.0 (a
// number with a decimal point, ...)" so it is not mistaken for the integer 256.
std::string value_for_message(const ParamSpec& spec, const ParamValue& v) {
  if (const auto* text = std::get_if<std::string>(&v)) return quoted(*text);
  if (const auto* d = std::get_if<double>(&v);
      d && spec.type == ParamType::kInt && std::isfinite(*d) && std::floor(*d) == *d)
    return fmt::format("{:.1f} (a number with a decimal point, not an integer)", *d);
  return to_string(v);
}

bool in_range(const ParamSpec& s, double x) {
  if (!std::isfinite(x)) return false;
  const bool lo_ok = s.min_open ? x > s.min : x >= s.min;
  const bool hi_ok = s.max_open ? x < s.max : x <= s.max;
  return lo_ok && hi_ok;
}

}  // namespace

ResolvedParams resolve(const ParamTable& table, const ParamSet& given, const std::string& context) {
  ResolvedParams out;
  out.context_ = context;
  const std::vector<std::string> known = table.names();

  for (const auto& [key, located] : given.values()) {
    const ParamSpec* spec = table.find(key);
    if (!spec) {
      throw Error(located.where, fmt::format("unknown key '{}' for {}{}; expected one of: {}", key,
                                             context, did_you_mean(key, known), join(known, ", ")));
    }
    std::optional<ParamValue> v = coerce(*spec, located.value);
    if (!v)
      throw Error(located.where,
                  fmt::format("key '{}' of {}: expected {}, got {}", key, context, spec->expected(),
                              value_for_message(*spec, located.value)));
    bool ok = true;
    std::string suggestion;  // for a choice: the closest allowed value
    if (const auto* d = std::get_if<double>(&*v)) ok = in_range(*spec, *d);
    if (const auto* i = std::get_if<int64_t>(&*v)) ok = in_range(*spec, double(*i));
    if (const auto* vec = std::get_if<glm::dvec3>(&*v))
      ok = std::isfinite(vec->x) && std::isfinite(vec->y) && std::isfinite(vec->z);
    if (const auto* str = std::get_if<std::string>(&*v)) {
      ok = spec->choices.empty() ||
           std::find(spec->choices.begin(), spec->choices.end(), *str) != spec->choices.end();
      if (!ok) suggestion = did_you_mean(*str, spec->choices);
    }
    if (!ok)
      throw Error(located.where, fmt::format("key '{}' of {}: expected {}, got {}{}", key, context,
                                             spec->expected(),
                                             value_for_message(*spec, located.value), suggestion));
    out.values_[key] = {*v, located.where};
    out.given_[key] = true;
  }
  for (const ParamSpec& s : table.specs()) {
    if (out.values_.count(s.name)) continue;
    out.values_[s.name] = {s.default_value, given.origin()};
    out.given_[s.name] = false;
  }
  return out;
}

const LocatedValue& ResolvedParams::at(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw Error(fmt::format("internal: {} has no parameter '{}'", context_, name));
  return it->second;
}

bool ResolvedParams::get_bool(const std::string& n) const {
  return std::get<bool>(at(n).value);
}
int64_t ResolvedParams::get_int(const std::string& n) const {
  return std::get<int64_t>(at(n).value);
}
double ResolvedParams::get_float(const std::string& n) const {
  return std::get<double>(at(n).value);
}
const std::string& ResolvedParams::get_string(const std::string& n) const {
  return std::get<std::string>(at(n).value);
}
glm::dvec3 ResolvedParams::get_vec3(const std::string& n) const {
  return std::get<glm::dvec3>(at(n).value);
}
const SourceLocation& ResolvedParams::where(const std::string& n) const {
  return at(n).where;
}
bool ResolvedParams::given(const std::string& n) const {
  return given_.count(n) && given_.at(n);
}

void ResolvedParams::fail(const std::string& name, const std::string& problem) const {
  throw Error(where(name), fmt::format("key '{}' of {}: {}", name, context_, problem));
}

}  // namespace occam
