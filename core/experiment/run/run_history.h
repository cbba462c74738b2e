#pragma once
// Every plan a results folder was run with, kept under runs/: a rerun with other settings
// replaces plan.json and the tables, but the points it does not cover stay on disk and the runs
// that computed them stay named. runs/<plan key>/ holds that plan's plan.json, the descriptor as
// read (descriptor.toml) and runs.jsonl, one line per run or shard run of it: when, which code,
// device and machine, and what it computed. A plan run again appends a line, not a folder.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiment/plan/plan.h"
#include "experiment/spec/descriptor.h"

namespace occam {

inline constexpr const char* kRunsFolder = "runs";

// The folder of `plan` under runs/: named by a hash of its point ids in order.
std::string plan_key(const Plan& plan);

// Writes runs/<plan key>/plan.json and descriptor.toml (the same content for every run of the
// plan, so shards may write them side by side).
void record_plan(const std::filesystem::path& dir, const Descriptor& descriptor, const Plan& plan);

// Appends `run` (a JSON object) as a line of runs/<plan key>/runs.jsonl.
void record_run(const std::filesystem::path& dir, const Plan& plan, const nlohmann::json& run);

// A plan the folder was run with, as runs/ holds it.
struct RecordedPlan {
  std::string key;
  std::vector<std::string> point_ids;
  std::vector<nlohmann::json> runs;  // runs.jsonl, oldest first; damaged lines left out
};

// Every plan under runs/, oldest first run first; a folder without a readable plan.json is
// left out.
std::vector<RecordedPlan> recorded_plans(const std::filesystem::path& dir);

// The finished points of the folder (a point folder with metrics.json), in name order.
std::vector<std::string> finished_point_ids(const std::filesystem::path& dir);

// Markdown: how many finished points the folder holds beyond `current` (the ids of the plan the
// tables cover), and which recorded plans they come from; "" when there are none.
std::string other_points_note(const std::filesystem::path& dir,
                              const std::vector<std::string>& current);

}  // namespace occam
