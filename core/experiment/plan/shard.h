#pragma once
// Shards: a plan's points divided among N independent runs (`occam run --shard I/N`, one SLURM
// array task each). The division depends on the plan alone, so every task computes the same one.
// Points that share a capture (or an environment map) stay in one shard, so that stage runs once;
// a unit is split only when there are fewer units than shards.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiment/plan/plan.h"

namespace occam {

struct Shard {
  size_t index = 0, count = 1;  // 0 <= index < count, as SLURM numbers array tasks
};

// "I/N"; a malformed text is an Error at `where`.
Shard parse_shard(const std::string& text, const std::string& where);
std::string to_string(const Shard& s);  // "I/N"

// The points that share a capture or environment-map key: the shard count with no stage repeated
// beyond the scene and its ground truth.
size_t capture_group_count(const Plan& plan);

// The shard of each point, in plan order.
std::vector<size_t> assign_shards(const Plan& plan, size_t count);

// The plan restricted to one shard, points in plan order; its stage counts are the shard's.
Plan shard_plan(const Plan& plan, const Shard& shard);

// How many stage runs the division adds over one whole run (a stage whose key is in two shards
// runs twice), and how the points spread.
std::string describe_shards(const Plan& plan, size_t count);

// Where a run writes its manifest: manifest.json for a whole run, shards/<I>-of-<N>.json for a
// shard, so that concurrent shards do not replace each other's.
std::filesystem::path manifest_path(const std::optional<Shard>& shard);

}  // namespace occam
