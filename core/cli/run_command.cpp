// `occam run <descriptor.toml>`: the README's main job. Until the sweep runner exists this reads
// the experiment, scene and impostor sections, runs the render job once per listed camera, and
// writes results/<experiment>/report.md.
#include <fmt/format.h>
#include <toml++/toml.h>
#include <CLI/CLI.hpp>

#include "cameras/registry.h"
#include "cli/commands.h"
#include "io/atomic_file.h"
#include "params/value_parse.h"
#include "render/render_job.h"
#include "util/suggest.h"
#include "vk/context.h"

namespace occam::cli {
namespace {

struct Descriptor {
  std::string file;
  std::string name;
  std::string mesh;
  int resolution = 256;
  std::vector<std::pair<std::string, SourceLocation>> cameras;
  std::map<std::string, ParamSet> camera_params;
};

void reject_unknown_keys(const toml::table& table, const std::vector<std::string>& allowed,
                         const std::string& file, const std::string& section) {
  for (const auto& [key, node] : table) {
    const std::string k(key.str());
    const toml::source_region& r = key.source();
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
      throw Error(SourceLocation{file, int(r.begin.line), int(r.begin.column)},
                  fmt::format("unknown key '{}' in [{}]{}; expected one of: {}", k, section,
                              did_you_mean(k, allowed), join(allowed, ", ")));
  }
}

const toml::table& require_table(const toml::table& root, const std::string& key,
                                 const std::string& file) {
  const toml::table* t = root[key].as_table();
  if (!t) throw Error(SourceLocation{file, 1}, fmt::format("missing section [{}]", key));
  return *t;
}

template <typename T>
T require(const toml::table& t, const std::string& key, const std::string& section,
          const std::string& file, const char* expected) {
  const toml::node* n = t.get(key);
  if (!n)
    throw Error(location_of(t, file),
                fmt::format("[{}] needs key '{}' ({})", section, key, expected));
  std::optional<T> v = n->value<T>();
  if (!v || n->is_floating_point() != std::is_floating_point_v<T>)
    throw Error(location_of(*n, file),
                fmt::format("key '{}.{}': expected {}", section, key, expected));
  return *v;
}

Descriptor read_descriptor(const std::string& file) {
  toml::table root;
  try {
    root = toml::parse_file(file);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw Error(SourceLocation{file, int(b.line), int(b.column)}, std::string(e.description()));
  }
  reject_unknown_keys(root, {"experiment", "scene", "impostor", "camera"}, file, "top level");
  Descriptor d;
  d.file = file;
  const toml::table& exp = require_table(root, "experiment", file);
  reject_unknown_keys(exp, {"name"}, file, "experiment");
  d.name = require<std::string>(exp, "name", "experiment", file, "a string");
  if (d.name.empty() || d.name.find('/') != std::string::npos ||
      d.name.find("..") != std::string::npos)
    throw Error(location_of(*exp.get("name"), file),
                "key 'experiment.name': expected a plain folder name");
  const toml::table& scene = require_table(root, "scene", file);
  reject_unknown_keys(scene, {"mesh"}, file, "scene");
  d.mesh = require<std::string>(scene, "mesh", "scene", file, "a mesh path or assimp:<path>");
  const toml::table& imp = require_table(root, "impostor", file);
  reject_unknown_keys(imp, {"cameras", "resolution"}, file, "impostor");
  const int64_t res =
      require<int64_t>(imp, "resolution", "impostor", file, "an integer in [1, 16384]");
  if (res < 1 || res > 16384)
    throw Error(location_of(*imp.get("resolution"), file),
                "key 'impostor.resolution': expected an integer in [1, 16384]");
  d.resolution = int(res);
  const toml::array* cams = imp["cameras"].as_array();
  if (!cams || cams->empty())
    throw Error(location_of(imp, file),
                "[impostor] needs key 'cameras' (a non-empty array of camera names)");
  for (const toml::node& c : *cams) {
    const SourceLocation where = location_of(c, file);
    if (!c.is_string())
      throw Error(where, "key 'impostor.cameras': expected an array of camera names");
    find_camera(c.as_string()->get(), where);
    d.cameras.emplace_back(c.as_string()->get(), where);
  }
  if (const toml::table* per_camera = root["camera"].as_table())
    for (const auto& [key, node] : *per_camera) {
      const std::string name(key.str());
      find_camera(name, location_of(node, file));
      if (!node.is_table())
        throw Error(location_of(node, file), fmt::format("[camera.{}] must be a table", name));
      d.camera_params[name] = params_from_toml(*node.as_table(), file);
      // Check types, ranges and names now, before any work starts.
      resolve(find_camera(name).parameters(), d.camera_params[name], "camera '" + name + "'");
    }
  return d;
}

}  // namespace

std::function<int()> add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run an experiment descriptor and write its report");
  auto file = std::make_shared<std::string>();
  auto results = std::make_shared<std::string>("results");
  cmd->add_option("descriptor", *file, "experiment descriptor (.toml)")->required();
  cmd->add_option("--results", *results, "results root folder")->capture_default_str();
  return [=]() {
    const Descriptor d = read_descriptor(*file);
    const std::filesystem::path root = std::filesystem::path(*results) / d.name;
    const vk::Context context;
    fmt::print("occam run: {} on {}: {} camera(s), {}\n", d.name, context.device_name(),
               d.cameras.size(), d.mesh);
    std::string report = fmt::format(
        "# {}\n\nMesh `{}`, {}x{} impostors, Vulkan device `{}`. Raster capture on Vulkan against "
        "exact capture "
        "through Embree.\n\n| camera | coverage agreement | same triangle | depth rel. error "
        "median | p99 | raster capture ms "
        "| exact ms |\n|---|---|---|---|---|---|---|\n",
        d.name, d.mesh, d.resolution, d.resolution, context.device_name());
    for (const auto& [camera, where] : d.cameras) {
      RenderJob job;
      job.mesh = d.mesh;
      job.camera = camera;
      job.camera_where = where;
      job.resolution = d.resolution;
      if (d.camera_params.count(camera)) job.camera_params = d.camera_params.at(camera);
      job.out_dir = root / camera;
      const RenderResult r = run_render_job(context, job);
      const ImpostorAgreement& a = r.agreement;
      fmt::print("[{}]\n{}\n", camera, summarize(r));
      report += fmt::format("| {} | {:.3f}% | {:.2f}% | {:.2e} | {:.2e} | {:.2f} | {:.1f} |\n",
                            camera, 100 * a.coverage_agreement,
                            a.both_covered ? 100.0 * a.same_triangle / a.both_covered : 100.0,
                            a.both_median, a.both_p99, r.raster_capture_ms, r.exact_ms);
    }
    report +=
        "\n| camera | raster capture | exact capture | depth error (log10, 1e-7..1e-2) "
        "|\n|---|---|---|---|\n";
    for (const auto& [camera, where] : d.cameras)
      report += fmt::format(
          "| {0} | ![]({0}/raster.colour.png) | ![]({0}/exact.colour.png) | "
          "![]({0}/depth_error.png) |\n",
          camera);
    report +=
        "\nImages: `<camera>/raster.colour.png`, `<camera>/exact.colour.png`, "
        "`<camera>/depth_error.png`; "
        "numbers: `<camera>/metrics.json`; all channels: `<camera>/*.exr`.\n";
    write_text_atomically(root / "report.md", report);
    fmt::print("report: {}\n", (root / "report.md").string());
    return context.message_count() == 0 ? 0 : 4;
  };
}

}  // namespace occam::cli
