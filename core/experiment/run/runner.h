#pragma once
// Runs a plan: computes the points that are missing, each stage once per key, and writes the
// store, results/<experiment>/ (store/store_layout.h). A rerun skips finished points of the same
// code version; a failed point is recorded and the sweep goes on; a store of another schema
// version is refused before anything is written; a store another process writes is refused, or
// waited for (store/writer_lock.h).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "experiment/plan/plan.h"
#include "experiment/plan/shard.h"
#include "experiment/spec/descriptor.h"
#include "intersect/marginal_cost.h"
#include "store/writer_lock.h"

namespace occam {

struct RunOptions {
  std::filesystem::path results_root = "results";
  bool force = false;      // recompute finished points
  bool fail_fast = false;  // stop at the first failed point
  // Run only this shard's points; its manifest goes to shards/, the tables to `occam merge`.
  std::optional<Shard> shard;
  // How a point's method and the exact trace are timed per ray (docs/metrics.md, time per ray);
  // empty: untimed (one call per frame, no exact trace), and a timed run computes such points
  // again. A finished point timed less thoroughly than this is computed again.
  std::optional<MarginalCostOptions> timing = MarginalCostOptions{};
  // Another process writing the experiment: wait for it to finish rather than refuse.
  bool wait = false;
  // The locks the caller took with lock_run and holds past the run (to write the report under
  // them); null: the run takes its own for its duration.
  const store::Locks* held = nullptr;
  // Called after each point with the points done and the plan's count; false stops the run
  // there, with the tables and manifest written for the points done (a rerun resumes).
  std::function<bool(size_t done, size_t total)> progress;
  // A line per point on stdout (false: a caller that reports progress itself).
  bool print_progress = true;
};

struct RunSummary {
  size_t points = 0, computed = 0, skipped = 0, failed = 0;
  bool stopped = false;  // RunOptions::progress stopped the run before its last point
  StageCounts ran;       // stages this run executed
  std::filesystem::path dir;
};

// What a run of `descriptor` locks in its results folder: a whole run the points and the
// experiment's files, a shard run the points shared with its siblings and its own shard.
store::Locks lock_run(const Descriptor& descriptor, const RunOptions& options);

RunSummary run_experiment(const Descriptor& descriptor, const Plan& plan,
                          const RunOptions& options);

// "<occam version>+<16 hex digits of the source stamp>" (util/build_info.h): a point computed
// by other code is recomputed.
std::string code_version();

}  // namespace occam
