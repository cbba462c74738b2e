#pragma once
// A section of typed settings: each key bound to a member of the struct S that holds it. The key's
// type comes from the member's, its default from the member's initialiser in S, and a key that
// names one of a set of choices is stored as the member's enum, so code reads fields, never keys.
// The same table gives the ParamTable that checks a descriptor's keys (params/param.h).
#include <array>
#include <cstdint>
#include <functional>
#include <iterator>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "params/param.h"
#include "util/name_table.h"

namespace occam {

// A numeric key's range, inclusive unless open at that end.
struct Range {
  double min = -1e300, max = 1e300;
  bool min_open = false, max_open = false;
};
// (min, max]: above min, up to max.
inline Range above(double min, double max) {
  return {min, max, true, false};
}
inline Range between(double min, double max) {
  return {min, max, false, false};
}

template <class S>
struct Field {
  ParamSpec spec;
  std::function<void(S&, const ParamValue&)> store;  // the checked value into its member
};

template <class S>
using FieldTable = std::vector<Field<S>>;

// A key whose value is the member itself: bool, int or int64_t (an integer key), double (a
// number), std::string or glm::dvec3.
template <class S, class M>
Field<S> field(std::string name, M S::*member, std::string doc, Range range = {}) {
  const M initial = S{}.*member;
  ParamSpec spec{std::move(name), ParamType::kString, ParamValue{},   std::move(doc),
                 range.min,       range.max,          range.min_open, range.max_open};
  std::function<void(S&, const ParamValue&)> store;
  if constexpr (std::is_same_v<M, bool>) {
    spec.type = ParamType::kBool;
    spec.default_value = initial;
    store = [member](S& s, const ParamValue& v) { s.*member = std::get<bool>(v); };
  } else if constexpr (std::is_integral_v<M>) {
    spec.type = ParamType::kInt;
    spec.default_value = int64_t(initial);
    store = [member](S& s, const ParamValue& v) { s.*member = M(std::get<int64_t>(v)); };
  } else if constexpr (std::is_same_v<M, double>) {
    spec.type = ParamType::kFloat;
    spec.default_value = initial;
    store = [member](S& s, const ParamValue& v) { s.*member = number_of(v); };
  } else if constexpr (std::is_same_v<M, std::string>) {
    spec.default_value = initial;
    store = [member](S& s, const ParamValue& v) { s.*member = std::get<std::string>(v); };
  } else {
    static_assert(std::is_same_v<M, glm::dvec3>, "a field is bool, integer, double, text or vec3");
    spec.type = ParamType::kVec3;
    spec.default_value = initial;
    store = [member](S& s, const ParamValue& v) { s.*member = std::get<glm::dvec3>(v); };
  }
  return {std::move(spec), std::move(store)};
}

// A key that names one of `values` (each spelt `name_of(value)`), stored as the enum.
template <class S, class E, class Values, class NameOf>
Field<S> choice(std::string name, E S::*member, const Values& values, NameOf name_of,
                std::string doc) {
  ParamSpec spec{std::move(name), ParamType::kString, std::string(name_of(S{}.*member)),
                 std::move(doc)};
  for (E value : values) spec.choices.emplace_back(name_of(value));
  std::vector<E> kept(std::begin(values), std::end(values));
  auto store = [member, kept, name_of](S& s, const ParamValue& v) {
    const std::string& text = std::get<std::string>(v);
    for (E value : kept)
      if (name_of(value) == text) s.*member = value;
  };
  return {std::move(spec), std::move(store)};
}

// A key that names one of `names`' values, stored as the enum.
template <class S, class E, size_t N>
Field<S> choice(std::string name, E S::*member, const NameTable<E, N>& names, std::string doc) {
  std::array<E, N> values;
  for (size_t i = 0; i < N; ++i) values[i] = names[i].first;
  return choice(
      std::move(name), member, values, [&names](E v) { return name_in(names, v); }, std::move(doc));
}

template <class S>
std::vector<ParamSpec> specs_of(const FieldTable<S>& fields) {
  std::vector<ParamSpec> specs;
  for (const Field<S>& f : fields) specs.push_back(f.spec);
  return specs;
}

// The settings from checked values: `find(name)` gives a key's value by its bare name, or null
// where planning left the key out of a point (it does not apply there), which keeps the default.
template <class S>
S read_fields(const FieldTable<S>& fields,
              const std::function<const ParamValue*(const std::string& name)>& find) {
  S s;
  for (const Field<S>& f : fields)
    if (const ParamValue* v = find(f.spec.name)) f.store(s, *v);
  return s;
}

}  // namespace occam
