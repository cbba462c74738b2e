#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cli/commands.h"
#include "jobs/render_job.h"
#include "params/value_parse.h"
#include "vk/context.h"

namespace occam::cli {

std::function<int()> add_render_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "render", "Capture one mesh with a camera on Vulkan and with Embree, and compare");
  auto job = std::make_shared<RenderJob>();
  auto sets = std::make_shared<std::vector<std::string>>();
  auto device = std::make_shared<std::string>();
  auto validation = std::make_shared<bool>(false);
  cmd->add_option("--mesh", job->mesh, "mesh file, or assimp:<path> inside assimp-testmodels")
      ->capture_default_str();
  cmd->add_option("--camera", job->camera, "camera model (see `occam cameras`)")
      ->capture_default_str();
  cmd->add_option("--resolution", job->resolution, "image width and height")
      ->check(CLI::Range(1, 16384))
      ->capture_default_str();
  cmd->add_option("--set", *sets, "camera parameter override, key=value (repeatable)");
  cmd->add_option("--out", job->out_dir, "output folder")
      ->capture_default_str()
      ->check(output_folder());
  cmd->add_option("--device", *device,
                  "Vulkan device name substring (default: OCCAM_DEVICE, else lavapipe)");
  cmd->add_flag("--validation", *validation,
                "enable the Khronos validation layer (also OCCAM_VALIDATION=1)");
  return [=]() {
    for (const auto& [key, value] : parse_assignments(*sets, "--set"))
      job->camera_params.set(key, value, SourceLocation{"--set " + key});
    vk::ContextOptions options = vk::ContextOptions::from_environment();
    if (!device->empty()) options.device_name = *device;
    options.validation = options.validation || *validation;
    const vk::Context context(options);
    fmt::print("occam render: {} with camera '{}' at {}x{} on {}\n", job->mesh, job->camera,
               job->resolution, job->resolution, context.device_name());
    const RenderResult result = run_render_job(context, *job);
    fmt::print("{}\n", summarize(result));
    fmt::print("wrote {} (EXR, PNG previews, metrics.json)\n", job->out_dir.string());
    if (context.message_count() > 0) {
      fmt::print(stderr, "occam: {} Vulkan validation message(s)\n", context.message_count());
      return 4;
    }
    return 0;
  };
}

}  // namespace occam::cli
