#include "experiment/plan/shape_keys.h"

#include <algorithm>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "experiment/spec/schema.h"
#include "util/suggest.h"

namespace occam {
namespace {

// Where the descriptor gives `key`, in its base or as a sweep axis; none when it does not.
std::optional<SourceLocation> where_given(const Descriptor& d, const std::string& key) {
  if (d.base.count(key)) return d.base.at(key).where;
  for (const SweepAxis& a : d.axes)
    if (std::find(a.keys.begin(), a.keys.end(), key) != a.keys.end()) return a.where;
  return std::nullopt;
}

}  // namespace

bool reads_shape_key(const std::string& object, const std::string& key) {
  const std::vector<std::string> keys = shape_keys(object);
  return std::find(keys.begin(), keys.end(), key.substr(std::string("shape.").size())) !=
         keys.end();
}

ShapeParams shape_of(const std::map<std::string, LocatedValue>& located,
                     const std::string& object) {
  std::map<std::string, LocatedValue> values;
  for (const auto& [k, v] : located)
    if (k.rfind("shape.", 0) == 0 && reads_shape_key(object, k)) values[k.substr(6)] = v;
  return ShapeParams(std::move(values));
}

void check_shape_keys_apply(const Descriptor& d, const Plan& plan) {
  std::set<std::string> objects;
  for (const Point& p : plan.points) objects.insert(p.settings.scene.object);
  for (const SchemaSection& section : experiment_schema()) {
    if (section.name != "shape") continue;
    for (const ParamSpec& spec : section.table.specs()) {
      const std::string key = "shape." + spec.name;
      const auto where = where_given(d, key);
      if (!where) continue;
      bool read = false;
      for (const std::string& object : objects) read |= reads_shape_key(object, key);
      if (read) continue;
      const std::vector<std::string> readers = objects_reading(spec.name);
      throw Error(*where, fmt::format("key '{}' sizes {}, but no point's scene.object is one "
                                      "(they are {}): it would change nothing; expected such an "
                                      "object or no '{}'",
                                      key, join(readers, " and "),
                                      join({objects.begin(), objects.end()}, ", "), key));
    }
  }
}

}  // namespace occam
