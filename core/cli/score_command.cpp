// `occam score CAMERA`: the suite run for a camera beside the built-in ones, ranked.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "experiment/score/score.h"
#include "experiment/score/score_report.h"

namespace occam::cli {

std::function<int()> add_score_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "score", "Rank a camera against the pinhole, SPOC and graph cameras on the standard suite");
  auto options = std::make_shared<ScoreOptions>();
  auto untimed = std::make_shared<bool>(false);
  cmd->add_option("camera", options->camera, "registered camera (see occam cameras)")->required();
  cmd->add_option("--set", options->sets,
                  "override a suite value, section.key=value or <camera>.key=value (repeatable)");
  cmd->add_flag("--tune", options->tune,
                "search the camera's declared parameters first (coordinate search)");
  cmd->add_flag("--untimed", *untimed, "rank on coverage alone, not against ns per ray");
  cmd->add_option("--out", options->out, "folder for score.md, score.json and plots")
      ->capture_default_str()
      ->check(output_folder());
  cmd->add_option("--cache", options->cache,
                  "results root the suite runs into; points in it are reused")
      ->capture_default_str()
      ->check(output_folder());
  cmd->add_option("--suite", options->suite,
                  "suite folder (VERSION and scene descriptors); default: experiments/suite in "
                  "the run-time data folder");
  cmd->add_flag("--force", options->force, "recompute points already in the cache");
  add_timing_option(*cmd, options->timing);
  return [=]() {
    options->timed = !*untimed;
    const ScoreResult result = run_score(*options);
    fmt::print("\n{}", score_markdown(result));
    fmt::print("score: {}\n", write_score(result, options->out).string());
    return result.run.failures.empty() ? 0 : 5;
  };
}

}  // namespace occam::cli
