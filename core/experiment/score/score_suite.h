#pragma once
// The score suite (experiments/suite/): fixed, versioned scene descriptors, each asking one
// question of a camera. run_suite runs every scene for a list of cameras through the normal
// runner into one cache folder, so points already computed by the same code (the built-in
// cameras', their ground truth and captures) are read back instead of computed again.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "experiment/plan/plan.h"
#include "intersect/marginal_cost.h"

namespace occam {

struct SuiteScene {
  std::string name;      // the descriptor's file stem: "occluder"
  std::string file;      // its path
  std::string question;  // its header comment, one line
};

struct Suite {
  std::string version;  // experiments/suite/VERSION
  std::vector<SuiteScene> scenes;
};

// experiments/suite/ in the run-time data folder (util/runtime_files.h).
std::filesystem::path default_suite_dir();
// VERSION and every *.toml in `dir`, in name order; a folder without them is an error.
Suite read_suite(const std::filesystem::path& dir);

// One camera's point on one scene: a method and an impostor resolution over the scene's frames.
// Shares are pooled over the frames (covered / truth hits of all of them); empty where no frame
// had a truth hit. Times: ns per ray is the median over frames (the first pays warm-up).
struct ScorePoint {
  std::string scene, camera, method, point;
  int64_t resolution = 0;
  size_t frames = 0, truth_hits = 0;
  std::optional<double> coverage, band_coverage, hidden_coverage;
  std::optional<double> position_error;  // mean over frames of the all-rays error, bounding radii
  std::optional<double> psnr_db;         // mean over frames
  double ns_per_ray = 0;
  double capture_ms = 0;  // the capture's GPU submission time
};

struct SuiteRunOptions {
  std::vector<std::string> cameras;  // each runs every scene
  // Methods each camera runs where it supports them; a --set intersect.method replaces them.
  std::vector<std::string> methods = {"curve", "dda", "hierarchical"};
  std::vector<std::string> sets;  // key=value over the suite's values, as `occam run --set`
  std::filesystem::path cache = "results/score-cache";
  bool force = false;  // recompute points already in the cache
  // How each point's method is timed per ray; empty: untimed (RunOptions::timing).
  std::optional<MarginalCostOptions> timing = MarginalCostOptions{};
};

struct SuiteRun {
  std::vector<ScorePoint> points;
  std::vector<std::string> failures;  // points that failed, and cameras with no method to run
  size_t computed = 0, reused = 0;
  StageCounts ran;
};

// The methods of `methods` that `camera`, at its defaults, can run.
std::vector<std::string> supported_methods(const std::string& camera,
                                           const std::vector<std::string>& methods);

SuiteRun run_suite(const Suite& suite, const SuiteRunOptions& options);

// A point's metrics.json (its frames pooled) as a ScorePoint's measures.
ScorePoint score_point_of(const std::string& metrics_json_text);

}  // namespace occam
