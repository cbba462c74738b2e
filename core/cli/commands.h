#pragma once
// The occam subcommands. Each registers its flags on the CLI11 app and returns the callback
// that runs it; main() maps exceptions to a message and a non-zero exit.
#include <functional>
#include <string>
#include <vector>

#include "experiment/spec/descriptor.h"
#include "intersect/marginal_cost.h"

namespace CLI {
class App;
class Validator;
}  // namespace CLI

namespace occam::cli {

std::function<int()> add_render_command(CLI::App& app);
std::function<int()> add_cameras_command(CLI::App& app);
std::function<int()> add_methods_command(CLI::App& app);
std::function<int()> add_run_command(CLI::App& app);
std::function<int()> add_compare_command(CLI::App& app);
std::function<int()> add_report_command(CLI::App& app);
std::function<int()> add_submit_command(CLI::App& app);
std::function<int()> add_status_command(CLI::App& app);
std::function<int()> add_merge_command(CLI::App& app);
std::function<int()> add_score_command(CLI::App& app);

// One line per parameter (name, type, default, doc, expected values), as `occam cameras describe`
// and `occam methods describe` list them.
void print_param_rows(const std::vector<ParamSpec>& specs);

// --timing-batch-ms: how long the shortest batch of a point's per-ray timing runs
// (intersect/marginal_cost.h), for `run` and `score`.
void add_timing_option(CLI::App& command, MarginalCostOptions& timing);

// The check of a flag naming a folder occam writes into (--results, --out, --cache): an empty
// path is refused.
CLI::Validator output_folder();

// A descriptor with its --set overrides applied, as `run` and `submit` read it.
Descriptor read_descriptor_with_sets(const std::string& file, const std::vector<std::string>& sets);

}  // namespace occam::cli
