#pragma once
// An enum's values with their spelling in descriptors, columns and messages, written once: the
// name of a value and the value of a name both read the one table.
#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "util/error.h"
#include "util/suggest.h"

namespace occam {

// In the order messages list them.
template <class E, size_t N>
using NameTable = std::array<std::pair<E, std::string_view>, N>;

template <class E, size_t N>
std::string_view name_in(const NameTable<E, N>& names, E value) {
  for (const auto& [v, name] : names)
    if (v == value) return name;
  return names[0].second;
}

// The value spelled `name`; an unknown name is an error at `where` that lists the known ones and
// suggests the closest. `what` names the kind of value ("intersection method").
template <class E, size_t N>
E value_in(const NameTable<E, N>& names, std::string_view name, std::string_view what,
           const SourceLocation& where) {
  std::vector<std::string> known;
  for (const auto& [v, spelling] : names) {
    if (spelling == name) return v;
    known.emplace_back(spelling);
  }
  throw Error(where, fmt::format("unknown {} '{}'{}; expected one of: {}", what, name,
                                 did_you_mean(std::string(name), known), join(known, ", ")));
}

}  // namespace occam
