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

std::function<int()> add_compare_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare", "Answer a reflector's rays with every intersection method and compare");
  auto job = std::make_shared<CompareJob>();
  auto methods = std::make_shared<std::vector<std::string>>();
  auto sets = std::make_shared<std::vector<std::string>>();
  auto reflector = std::make_shared<std::string>("sphere");
  auto centre = std::make_shared<std::vector<double>>(std::vector<double>{2.2, 0.0, 0.0});
  cmd->add_option("--mesh", job->mesh, "mesh (scaled to bounding radius 1 at the origin)")
      ->capture_default_str();
  cmd->add_option("--camera", job->camera, "impostor camera model")->capture_default_str();
  cmd->add_option("--resolution", job->impostor_resolution, "impostor width and height")
      ->check(CLI::Range(8, 8192))
      ->capture_default_str();
  cmd->add_option("--eye-resolution", job->eye_resolution, "eye image width and height")
      ->check(CLI::Range(8, 4096))
      ->capture_default_str();
  cmd->add_option("--reflector", *reflector, "sphere, plane or torus")
      ->check(CLI::IsMember({"sphere", "plane", "torus"}))
      ->capture_default_str();
  cmd->add_option("--reflector-centre", *centre,
                  "reflector centre (bounding radii from the object)")
      ->expected(3);
  cmd->add_option("--reflector-radius", job->reflector.radius, "reflector radius")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  auto eye = std::make_shared<std::vector<double>>();
  cmd->add_option("--eye", *eye, "eye position (default: beside the object, facing the reflector)")
      ->expected(3);
  cmd->add_option("--eye-fov", job->eye.fov_y_deg, "eye field of view, degrees")
      ->check(CLI::Range(1.0, 170.0))
      ->capture_default_str();
  cmd->add_option("--methods", *methods, "methods to run (default: all)");
  for (const IntersectKnob& knob : kIntersectKnobs) {
    if (*knob.compare_flag == '\0') continue;
    std::visit(
        [&](auto member) {
          auto& field = job->params.*member;
          // An integer knob's range in integers, so its help reads [1 - 1048576].
          using Bound = std::conditional_t<std::is_integral_v<std::decay_t<decltype(field)>>,
                                           int64_t, double>;
          cmd->add_option(knob.compare_flag, field, knob.doc)
              ->check(CLI::Range(Bound(knob.min), Bound(knob.max)))
              ->capture_default_str();
        },
        knob.member);
  }
  cmd->add_flag("--exact-impostor", job->exact_impostor,
                "answer from the Embree-captured impostor");
  cmd->add_option("--set", *sets, "impostor camera parameter override, key=value (repeatable)");
  cmd->add_option("--out", job->out_dir, "output folder")
      ->capture_default_str()
      ->check(output_folder());
  return [=]() {
    for (const auto& [key, value] : parse_assignments(*sets, "--set"))
      job->camera_params.set(key, value, SourceLocation{"--set " + key});
    if (!methods->empty()) {
      job->methods.clear();
      for (const std::string& m : *methods)
        job->methods.push_back(parse_method(m, SourceLocation{"--methods"}));
    }
    job->reflector.center = {(*centre)[0], (*centre)[1], (*centre)[2]};
    if (!eye->empty()) job->eye.position = {(*eye)[0], (*eye)[1], (*eye)[2]};
    job->reflector = make_reflector(*reflector, job->reflector.center, job->reflector.radius);
    const vk::Context context;
    fmt::print("occam compare: {} reflected in a {}, impostor {} {}x{}, on {}\n", job->mesh,
               *reflector, job->camera, job->impostor_resolution, job->impostor_resolution,
               context.device_name());
    const CompareResult r = run_compare_job(context, *job);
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
    return context.message_count() == 0 ? 0 : 4;
  };
}

}  // namespace occam::cli
