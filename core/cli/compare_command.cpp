#include <type_traits>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "intersect/intersect_params.h"
#include "jobs/compare_job.h"
#include "params/value_parse.h"
#include "reflect/reflector_setup.h"
#include "vk/context.h"

namespace occam::cli {

namespace {

// What the command line fills in, read when the command runs.
struct CompareArgs {
  CompareJob job;
  std::vector<std::string> methods, sets;
  std::string reflector = "sphere";
  std::vector<double> centre{2.2, 0.0, 0.0};
  std::vector<double> eye;
};

// The object, impostor, reflector and eye.
void add_scene_options(CLI::App* cmd, CompareArgs& args) {
  CompareJob& job = args.job;
  cmd->add_option("--mesh", job.mesh, "mesh (scaled to bounding radius 1 at the origin)")
      ->capture_default_str();
  cmd->add_option("--camera", job.camera, "impostor camera model")->capture_default_str();
  cmd->add_option("--resolution", job.impostor_resolution, "impostor width and height")
      ->check(CLI::Range(8, 8192))
      ->capture_default_str();
  cmd->add_option("--eye-resolution", job.eye_resolution, "eye image width and height")
      ->check(CLI::Range(8, 4096))
      ->capture_default_str();
  cmd->add_option("--reflector", args.reflector, "sphere, plane or torus")
      ->check(CLI::IsMember({"sphere", "plane", "torus"}))
      ->capture_default_str();
  cmd->add_option("--reflector-centre", args.centre,
                  "reflector centre (bounding radii from the object)")
      ->expected(3);
  cmd->add_option("--reflector-radius", job.reflector.radius, "reflector radius")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--eye", args.eye,
                  "eye position (default: beside the object, facing the reflector)")
      ->expected(3);
  cmd->add_option("--eye-fov", job.eye.fov_y_deg, "eye field of view, degrees")
      ->check(CLI::Range(1.0, 170.0))
      ->capture_default_str();
}

// The methods to run and each intersection knob that compare exposes.
void add_method_options(CLI::App* cmd, CompareArgs& args) {
  cmd->add_option("--methods", args.methods, "methods to run (default: all)");
  for (const IntersectKnob& knob : kIntersectKnobs) {
    if (*knob.compare_flag == '\0') continue;
    std::visit(
        [&](auto member) {
          auto& field = args.job.params.*member;
          // An integer knob's range in integers, so its help reads [1 - 1048576].
          using Bound = std::conditional_t<std::is_integral_v<std::decay_t<decltype(field)>>,
                                           int64_t, double>;
          cmd->add_option(knob.compare_flag, field, knob.doc)
              ->check(CLI::Range(Bound(knob.min), Bound(knob.max)))
              ->capture_default_str();
        },
        knob.member);
  }
}

// The job as the parsed options give it: overrides, methods, reflector and eye.
void finish_job(CompareArgs& args) {
  CompareJob& job = args.job;
  for (const auto& [key, value] : parse_assignments(args.sets, "--set"))
    job.camera_params.set(key, value, SourceLocation{"--set " + key});
  if (!args.methods.empty()) {
    job.methods.clear();
    for (const std::string& m : args.methods)
      job.methods.push_back(parse_method(m, SourceLocation{"--methods"}));
  }
  job.reflector.center = {args.centre[0], args.centre[1], args.centre[2]};
  if (!args.eye.empty()) job.eye.position = {args.eye[0], args.eye[1], args.eye[2]};
  job.reflector = make_reflector(args.reflector, job.reflector.center, job.reflector.radius);
}

void print_compare_summary(const CompareResult& r) {
  fmt::print(
      "{} rays, {} hit the object in the ground truth ({} hidden from the impostor camera)\n",
      r.rays, r.truth_hits, r.hidden_truth_hits);
  for (const MethodMetrics& m : r.gpu)
    fmt::print(
        "  {:<14} coverage {:6.2f}%  band {:6.2f}%  false hits {:5.2f}%  position error (all "
        "rays) {}  {:.1f} ns/ray (GPU)\n",
        m.method, 100 * m.coverage, 100 * m.band_coverage, 100 * m.false_hit_rate,
        m.position_error_all_mean ? fmt::format("{:.4f}", *m.position_error_all_mean) : "—",
        m.ns_per_ray);
  fmt::print("table: {}\n", r.table_md.string());
}

int run_compare(CompareArgs& args) {
  finish_job(args);
  const CompareJob& job = args.job;
  const vk::Context context;
  fmt::print("occam compare: {} reflected in a {}, impostor {} {}x{}, on {}\n", job.mesh,
             args.reflector, job.camera, job.impostor_resolution, job.impostor_resolution,
             context.device_name());
  print_compare_summary(run_compare_job(context, job));
  return context.message_count() == 0 ? 0 : 4;
}

}  // namespace

std::function<int()> add_compare_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare", "Answer a reflector's rays with every intersection method and compare");
  auto args = std::make_shared<CompareArgs>();
  add_scene_options(cmd, *args);
  add_method_options(cmd, *args);
  cmd->add_flag("--exact-impostor", args->job.exact_impostor,
                "answer from the Embree-captured impostor");
  cmd->add_option("--set", args->sets,
                  "impostor camera parameter override, key=value (repeatable)");
  cmd->add_option("--out", args->job.out_dir, "output folder")
      ->capture_default_str()
      ->check(output_folder());
  return [args]() { return run_compare(*args); };
}

}  // namespace occam::cli
