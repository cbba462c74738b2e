#include "experiment/spec/descriptor.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "cameras/registry.h"
#include "experiment/spec/frame_sections.h"
#include "experiment/spec/schema.h"
#include "io/text_file.h"
#include "params/value_parse.h"
#include "util/suggest.h"

namespace occam {
namespace {

SourceLocation key_location(const toml::key& key, const std::string& file) {
  const toml::source_region& r = key.source();
  return {file, int(r.begin.line), int(r.begin.column)};
}

// The tables a descriptor may hold.
std::vector<std::string> section_names() {
  std::vector<std::string> names = schema_section_names();
  names.push_back("camera");
  names.push_back("sweep");
  return names;
}

// A sweep axis's values: an array, or an inclusive linear or logarithmic range.
std::vector<LocatedValue> axis_values(const std::string& key, const toml::node& node,
                                      const std::string& file) {
  const SourceLocation where = location_of(node, file);
  std::vector<LocatedValue> values;
  if (const toml::array* a = node.as_array()) {
    for (const toml::node& v : *a)
      values.push_back({value_from_toml(v, file, key), location_of(v, file)});
  } else if (const toml::table* t = node.as_table()) {
    const bool log = t->contains("log");
    const toml::array* r = (*t)[log ? "log" : "range"].as_array();
    if (t->size() != 1 || !r || r->size() != 3)
      throw Error(
          where,
          fmt::format(
              "sweep '{}': expected an array of values, {{ range = [start, stop, step] }} or "
              "{{ log = [start, stop, count] }}",
              key));
    double x[3];
    for (size_t i = 0; i < 3; ++i) {
      const auto v = r->get(i)->value<double>();
      if (!v || !std::isfinite(*v))
        throw Error(where, fmt::format("sweep '{}': range bounds must be finite numbers", key));
      x[i] = *v;
    }
    const bool integers =
        r->get(0)->is_integer() && r->get(1)->is_integer() && (log || r->get(2)->is_integer());
    if (log) {
      const int n = int(x[2]);
      if (!(x[0] > 0 && x[1] > 0) || n < 1 || double(n) != x[2])
        throw Error(where, fmt::format("sweep '{}': log = [start, stop, count] needs positive "
                                       "bounds and a whole count >= 1",
                                       key));
      for (int i = 0; i < n; ++i) {
        const double v = n == 1 ? x[0] : x[0] * std::pow(x[1] / x[0], double(i) / (n - 1));
        values.push_back({integers ? ParamValue(int64_t(std::llround(v))) : ParamValue(v), where});
      }
    } else {
      if (!(x[2] != 0) || (x[1] - x[0]) / x[2] < 0 || (x[1] - x[0]) / x[2] > 1e5)
        throw Error(
            where,
            fmt::format(
                "sweep '{}': range = [start, stop, step] needs a step of the sign of stop - start "
                "and at most 100000 values",
                key));
      const int n = int(std::floor((x[1] - x[0]) / x[2] + 1e-9)) + 1;
      for (int i = 0; i < n; ++i) {
        const double v = x[0] + i * x[2];
        values.push_back({integers ? ParamValue(int64_t(std::llround(v))) : ParamValue(v), where});
      }
    }
  } else {
    throw Error(where,
                fmt::format("sweep '{}': expected an array of values or a range table", key));
  }
  if (values.empty())
    throw Error(where, fmt::format("sweep '{}' is empty: give at least one value", key));
  for (LocatedValue& v : values) v.value = check_key(key, v.value, v.where);
  return values;
}

// [scene.eye_path] and [scene.motion]: their keys as <section>.<key>; an eye path's positions
// may be a TOML array of eyes.
void read_subsection(const std::string& section, const toml::node& node,
                     const SourceLocation& where, const std::string& file, Descriptor& d) {
  const toml::table* table = node.as_table();
  if (!table)
    throw Error(where, fmt::format("[{}] must be a table (kind = ..., frames = 16, ...)", section));
  for (const auto& [k, v] : *table) {
    const std::string full = section + "." + std::string(k.str());
    const SourceLocation at = key_location(k, file);
    const ParamValue value = full == std::string(kEyePathPrefix) + "positions" && v.is_array()
                                 ? ParamValue(eye_positions_text(v, file))
                                 : value_from_toml(v, file, full);
    d.base[full] = {check_key(full, value, at), at};
  }
}

}  // namespace

std::string canonical_key(const std::string& key) {
  // [camera.spoc] pole = ... in a descriptor is the key spoc.pole; accept it spelled that way.
  constexpr std::string_view kCamera = "camera.";
  if (key.rfind(kCamera, 0) == 0 && key.find('.', kCamera.size()) != std::string::npos)
    return key.substr(kCamera.size());
  return key;
}

ParamValue check_key(const std::string& key, const ParamValue& value, const SourceLocation& where) {
  const size_t dot = key.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size())
    throw Error(
        where,
        fmt::format("key '{}': expected section.key (for example impostor.resolution)", key));
  if (const SchemaSection* s = section_of_key(key)) {
    const std::string name = key.substr(s->name.size() + 1);
    ParamSet one(where);
    one.set(name, value, where);
    const ResolvedParams r = resolve(s->table, one, "[" + s->name + "]");
    return r.values().at(name).value;
  }
  const std::string section = key.substr(0, dot), name = key.substr(dot + 1);
  ParamSet one(where);
  one.set(name, value, where);
  const std::vector<std::string> cameras = camera_names();
  if (std::find(cameras.begin(), cameras.end(), section) == cameras.end()) {
    // The sections a key can name: [sweep] holds axes, not keys, and a camera's table is
    // spelled "<camera>.<key>".
    std::vector<std::string> sections = schema_section_names();
    sections.insert(sections.end(), cameras.begin(), cameras.end());
    const std::string hint = section == "sweep" || section == "camera"
                                 ? fmt::format(" ([{}] holds no keys of its own here)", section)
                                 : did_you_mean(section, sections);
    throw Error(where, fmt::format("key '{}': unknown section '{}'{}; expected one of: {}", key,
                                   section, hint, join(sections, ", ")));
  }
  const ResolvedParams r =
      resolve(find_camera(section, where).parameters(), one, "camera '" + section + "'");
  return r.values().at(name).value;
}

Descriptor read_descriptor(const std::string& file) {
  // A descriptor is text a person writes: a few MiB bound it (/dev/zero would not end).
  constexpr size_t kMaxDescriptorBytes = size_t(4) << 20;
  return parse_descriptor(
      read_text_file(file, kMaxDescriptorBytes, "an experiment descriptor (.toml file)"), file);
}

// Arrays and inline tables nested deeper than a descriptor ever needs are refused before the
// TOML parser, whose recursion they would take deep into the stack.
void check_nesting(const std::string& text, const std::string& file) {
  constexpr int kMaxDepth = 16;
  int depth = 0, line = 1, column = 0;
  char quote = 0;  // inside a '...' or "..." string
  bool comment = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    ++column;
    if (c == '\n') {
      ++line;
      column = 0;
      comment = false;
      continue;
    }
    if (comment) continue;
    if (quote) {
      if (c == '\\' && quote == '"')
        ++i;
      else if (c == quote)
        quote = 0;
      continue;
    }
    if (c == '#') {
      comment = true;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxDepth)
        throw Error(SourceLocation{file, line, column},
                    fmt::format("arrays or tables nested more than {} deep; expected a flat "
                                "descriptor",
                                kMaxDepth));
    } else if ((c == ']' || c == '}') && depth > 0)
      --depth;
  }
}

namespace {

// One [[sweep.zip]] group: its axes move together, so they must have as many values each.
SweepAxis zipped_axes(const toml::node& g, const std::string& file) {
  const toml::table* group = g.as_table();
  if (!group || group->empty())
    throw Error(location_of(g, file), "a [[sweep.zip]] group needs at least one axis");
  SweepAxis axis;
  axis.where = location_of(g, file);
  for (const auto& [zk, zv] : *group) {
    axis.keys.push_back(canonical_key(std::string(zk.str())));
    const std::vector<LocatedValue> values = axis_values(axis.keys.back(), zv, file);
    if (axis.values.empty()) axis.values.resize(values.size());
    if (values.size() != axis.values.size())
      throw Error(key_location(zk, file),
                  fmt::format("zipped axis '{}' has {} values; the group's first has {}",
                              axis.keys.back(), values.size(), axis.values.size()));
    for (size_t i = 0; i < values.size(); ++i) axis.values[i].push_back(values[i]);
  }
  return axis;
}

void read_sweep(const toml::table& table, const std::string& file, Descriptor& d) {
  for (const auto& [axis_key, axis_node] : table) {
    const std::string k(axis_key.str());
    if (k == "zip") {
      const toml::array* groups = axis_node.as_array();
      if (!groups)
        throw Error(key_location(axis_key, file),
                    "sweep.zip must be an array of tables ([[sweep.zip]])");
      for (const toml::node& g : *groups) d.axes.push_back(zipped_axes(g, file));
      continue;
    }
    SweepAxis axis;
    axis.keys = {canonical_key(k)};
    axis.where = key_location(axis_key, file);
    for (LocatedValue& v : axis_values(axis.keys[0], axis_node, file)) axis.values.push_back({v});
    d.axes.push_back(std::move(axis));
  }
}

// [camera.<name>] tables: their keys as <name>.<key>.
void read_cameras(const toml::table& table, const std::string& file, Descriptor& d) {
  for (const auto& [cam_key, cam_node] : table) {
    const std::string cam(cam_key.str());
    find_camera(cam, key_location(cam_key, file));
    const toml::table* params = cam_node.as_table();
    if (!params)
      throw Error(key_location(cam_key, file), fmt::format("[camera.{}] must be a table", cam));
    for (const auto& [pk, pv] : *params) {
      const std::string k = cam + "." + std::string(pk.str());
      const SourceLocation at = key_location(pk, file);
      d.base[k] = {check_key(k, value_from_toml(pv, file, k), at), at};
    }
  }
}

void read_plain_section(const std::string& section, const toml::table& table,
                        const std::string& file, Descriptor& d) {
  for (const auto& [k, v] : table) {
    const std::string full = section + "." + std::string(k.str());
    const SourceLocation at = key_location(k, file);
    if (full + "." == kEyePathPrefix || full + "." == kMotionPrefix) {
      read_subsection(full, v, at, file, d);
      continue;
    }
    d.base[full] = {check_key(full, value_from_toml(v, file, full), at), at};
  }
}

// The experiment's name, and each swept key swept once and not from [experiment].
void check_name_and_axes(const std::string& file, Descriptor& d) {
  const auto name = d.base.find("experiment.name");
  if (name == d.base.end())
    throw Error(SourceLocation{file, 1},
                "[experiment] needs key 'name' (a plain folder name for results/<name>/)");
  d.name = checked_experiment_name(std::get<std::string>(name->second.value), name->second.where);
  std::map<std::string, SourceLocation> swept;
  for (const SweepAxis& a : d.axes)
    for (const std::string& k : a.keys) {
      if (k.rfind("experiment.", 0) == 0)
        throw Error(a.where, fmt::format("'{}' cannot be swept", k));
      // Two axes over one key: the later would silently replace the earlier's values.
      if (const auto [it, fresh] = swept.emplace(k, a.where); !fresh)
        throw Error(a.where, fmt::format("sweep key '{}' is also swept at {}; sweep each key once "
                                         "(as a plain axis or inside one [[sweep.zip]] group)",
                                         k, it->second.str()));
    }
}

}  // namespace

Descriptor parse_descriptor(const std::string& text, const std::string& file) {
  Descriptor d;
  d.file = file;
  d.text = text;
  check_nesting(text, file);
  toml::table root;
  try {
    root = toml::parse(d.text, file);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw Error(SourceLocation{file, int(b.line), int(b.column)}, std::string(e.description()));
  }
  const std::vector<std::string> sections = section_names();
  for (const auto& [key, node] : root) {
    const std::string section(key.str());
    const SourceLocation where = key_location(key, file);
    if (std::find(sections.begin(), sections.end(), section) == sections.end())
      throw Error(where, fmt::format("unknown section [{}]{}; expected one of: {}", section,
                                     did_you_mean(section, sections), join(sections, ", ")));
    const toml::table* table = node.as_table();
    if (!table) throw Error(where, fmt::format("[{}] must be a table", section));
    if (section == "sweep")
      read_sweep(*table, file, d);
    else if (section == "camera")
      read_cameras(*table, file, d);
    else
      read_plain_section(section, *table, file, d);
  }
  check_name_and_axes(file, d);
  return d;
}

std::string checked_experiment_name(const std::string& name, const SourceLocation& where) {
  // Results go to <root>/<name>: anything but a plain folder name could leave the root or land
  // on the root's own files.
  constexpr size_t kMaxLength = 128;
  const bool plain =
      !name.empty() && name.size() <= kMaxLength &&
      name.find_first_not_of('.') != std::string::npos &&
      std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
      });
  if (!plain)
    throw Error(where, fmt::format("key 'experiment.name' = {}: expected a plain folder name of "
                                   "letters, digits, '_', '-' and '.' (not only dots), at most {} "
                                   "characters",
                                   quoted(name), kMaxLength));
  return name;
}

void apply_override(Descriptor& d, const std::string& given_key, const ParamValue& value,
                    const SourceLocation& where) {
  const std::string key = canonical_key(given_key);
  const ParamValue checked = check_key(key, value, where);
  if (key == "experiment.name")
    d.name = checked_experiment_name(std::get<std::string>(checked), where);
  // The key leaves its axis: a plain axis goes, a [[sweep.zip]] group goes on with its other
  // keys, so the override holds for every point as it says.
  for (auto it = d.axes.begin(); it != d.axes.end(); ++it) {
    const auto k = std::find(it->keys.begin(), it->keys.end(), key);
    if (k == it->keys.end()) continue;
    const auto index = k - it->keys.begin();
    it->keys.erase(k);
    for (std::vector<LocatedValue>& values : it->values) values.erase(values.begin() + index);
    if (it->keys.empty()) d.axes.erase(it);
    break;
  }
  d.base[key] = {checked, where};
}

}  // namespace occam
