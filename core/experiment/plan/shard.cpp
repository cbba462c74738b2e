#include "experiment/plan/shard.h"

#include <algorithm>
#include <charconv>
#include <map>

#include <fmt/format.h>

#include "store/store_layout.h"
#include "util/error.h"

namespace occam {
namespace {

// Points (indices in plan order) that share a capture or an environment map, in the order of
// their first point.
std::vector<std::vector<size_t>> capture_groups(const Plan& plan) {
  std::vector<std::vector<size_t>> groups;
  std::map<std::string, size_t> group_of;
  for (size_t i = 0; i < plan.points.size(); ++i) {
    const Point& p = plan.points[i];
    const std::string key = p.capture_key.empty() ? "envmap/" + p.envmap_key : p.capture_key;
    auto [it, fresh] = group_of.emplace(key, groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(i);
  }
  return groups;
}

size_t parse_count(const std::string& text) {
  size_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return size_t(-1);
  return v;
}

}  // namespace

Shard parse_shard(const std::string& text, const std::string& where) {
  const size_t slash = text.find('/');
  Shard s;
  if (slash != std::string::npos) {
    s.index = parse_count(text.substr(0, slash));
    s.count = parse_count(text.substr(slash + 1));
  }
  if (slash == std::string::npos || s.index == size_t(-1) || s.count == size_t(-1) ||
      s.count == 0 || s.index >= s.count)
    throw Error(SourceLocation{where},
                fmt::format("expected I/N with 0 <= I < N (shard I of N), got \"{}\"", text));
  return s;
}

std::string to_string(const Shard& s) {
  return fmt::format("{}/{}", s.index, s.count);
}

size_t capture_group_count(const Plan& plan) {
  return capture_groups(plan).size();
}

std::vector<size_t> assign_shards(const Plan& plan, size_t count) {
  std::vector<std::vector<size_t>> units = capture_groups(plan);
  // Too few units for the shards: halve the largest (the first of equals) until there are enough.
  while (units.size() < count) {
    auto largest = std::max_element(units.begin(), units.end(), [](const auto& a, const auto& b) {
      return a.size() < b.size();
    });
    if (largest == units.end() || largest->size() < 2) break;
    std::vector<size_t> second(largest->begin() + long(largest->size() + 1) / 2, largest->end());
    largest->resize(largest->size() - second.size());
    units.insert(largest + 1, std::move(second));
  }
  // Consecutive units per shard, each shard near an equal part of the points still to place,
  // leaving at least one unit for every shard after it.
  std::vector<size_t> shard_of(plan.points.size(), 0);
  size_t u = 0, left = plan.points.size();
  for (size_t s = 0; s < count && u < units.size(); ++s) {
    const double target = double(left) / double(count - s);
    size_t load = 0;
    do {
      for (size_t i : units[u]) shard_of[i] = s;
      load += units[u].size();
      ++u;
    } while (u < units.size() && (s + 1 == count || (units.size() - u > count - s - 1 &&
                                                     2.0 * double(load + units[u].size()) <=
                                                         2.0 * target + double(units[u].size()))));
    left -= load;
  }
  return shard_of;
}

Plan shard_plan(const Plan& plan, const Shard& shard) {
  const std::vector<size_t> shard_of = assign_shards(plan, shard.count);
  Plan part;
  for (size_t i = 0; i < plan.points.size(); ++i)
    if (shard_of[i] == shard.index) part.points.push_back(plan.points[i]);
  part.stages = count_stages(part.points);
  return part;
}

std::string describe_shards(const Plan& plan, size_t count) {
  const std::vector<size_t> shard_of = assign_shards(plan, count);
  std::vector<std::vector<Point>> parts(count);
  for (size_t i = 0; i < plan.points.size(); ++i) parts[shard_of[i]].push_back(plan.points[i]);
  StageCounts sum;
  size_t fewest = plan.points.size(), most = 0;
  for (const auto& part : parts) {
    if (!part.empty()) sum += count_stages(part);
    fewest = std::min(fewest, part.size());
    most = std::max(most, part.size());
  }
  // The stages a division can repeat: those whose runs points share by key.
  std::string added;
  for (const StageDef& stage : stage_table())
    if (stage.make_key)
      added += fmt::format("{}{} {}", added.empty() ? "" : ", ", stage.name,
                           sum[stage.id] - plan.stages[stage.id]);
  return fmt::format("{} shard(s) of {} to {} point(s); stage runs added by the division: {}\n",
                     count, fewest, most, added);
}

std::filesystem::path manifest_path(const std::optional<Shard>& shard) {
  if (!shard) return store::kManifestFile;
  return std::filesystem::path(store::kShardsFolder) /
         fmt::format("{}-of-{}.json", shard->index, shard->count);
}

}  // namespace occam
