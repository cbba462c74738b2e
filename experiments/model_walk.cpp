// Walks a folder of meshes (by default Debian's assimp-testmodels) and captures each one as the
// quickstart does (normalized to the unit sphere, impostor camera at the reflector's centre,
// 256^2) with the pinhole and with the SPOC, at the SPOC's defaults and at the quickstart's
// settings. Prints one line per mesh and the counts the SPOC's capture is held to.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cameras/registry.h"
#include "capture/raster_capture.h"
#include "impostor/placement.h"
#include "scene/mesh_import.h"
#include "util/error.h"
#include "vk/context.h"

namespace occam {
namespace {

constexpr int kResolution = 256;
constexpr size_t kMaxTriangles = 200'000;
constexpr double kTimeRatio = 3.0;  // the SPOC may take this many times the pinhole's time
const glm::dvec3 kEye(2.2, 0, 0);   // quickstart.toml's reflector centre
constexpr int kRuns = 3;

struct Outcome {
  bool ok = false;
  double wall_ms = 0;
  size_t drawn = 0;
  std::string error;
};

// One capture, timed as the fastest of kRuns after a first run that pays lavapipe's shader
// compile (the machine is shared, so the minimum is the stable figure).
Outcome capture(RasterCapture& raster, const Scene& scene, const std::string& camera,
                const ParamSet& overrides) {
  Outcome o;
  try {
    ParamSet params = place_camera_at(camera, kEye, scene.bounding_sphere(), kResolution);
    for (const auto& [key, value] : overrides.values()) params.set(key, value.value, value.where);
    const auto cam = make_camera<float>(camera, params);
    raster.capture(scene, *cam);
    o.wall_ms = std::numeric_limits<double>::infinity();
    for (int run = 0; run < kRuns; ++run) {
      CaptureTiming timing;
      raster.capture(scene, *cam, &timing);
      o.wall_ms = std::min(o.wall_ms, timing.wall_ms);
      o.drawn = timing.triangles_drawn;
    }
    o.ok = true;
  } catch (const std::exception& e) {
    o.error = e.what();
  }
  return o;
}

ParamSet quickstart_spoc() {
  ParamSet p(SourceLocation{"quickstart.toml"});
  p.set("profile", std::string("bump"));
  p.set("displacement", 0.5);
  p.set("falloff_radius", 3.0);
  p.set("ramp_start", -0.75);
  p.set("ramp_end", -0.25);
  return p;
}

bool is_mesh_file(const std::filesystem::path& path) {
  static const std::vector<std::string> skip = {".bin", ".png", ".jpg",  ".jpeg", ".glsl", ".txt",
                                                ".md",  ".mtl", ".tga",  ".bmp",  ".dds",  ".gz",
                                                ".zip", ".py",  ".json", ".xsd",  ".log",  ".raw"};
  std::string ext = path.extension().string();
  for (char& c : ext) c = char(std::tolower(c));
  for (const std::string& s : skip)
    if (ext == s) return false;
  return true;
}

int walk(const std::filesystem::path& root, const std::string& only) {
  const vk::Context context(vk::ContextOptions::from_environment());
  RasterCapture pinhole(context, "pinhole", kResolution, kResolution);
  RasterCapture spoc(context, "spoc", kResolution, kResolution);
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
    if (entry.is_regular_file() && is_mesh_file(entry.path()) &&
        entry.path().string().find(only) != std::string::npos)
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  int loaded = 0, pinhole_ok = 0, spoc_default_ok = 0, spoc_quick_ok = 0, within = 0;
  for (const auto& path : files) {
    Scene scene;
    try {
      TriangleMesh mesh = load_mesh(path.string(), {.normalize_to_unit_sphere = true});
      if (mesh.triangle_count() > kMaxTriangles) continue;
      scene.objects.push_back({path.string(), std::move(mesh)});
    } catch (const std::exception&) {
      continue;  // not a mesh assimp reads, or an intentionally broken file
    }
    ++loaded;
    const std::string name = std::filesystem::relative(path, root).string();
    const Outcome p = capture(pinhole, scene, "pinhole", {});
    if (!p.ok) {
      fmt::print("{}: {} triangles, pinhole failed: {}\n", name, scene.triangle_count(), p.error);
      continue;
    }
    ++pinhole_ok;
    const Outcome d = capture(spoc, scene, "spoc", {});
    const Outcome q = capture(spoc, scene, "spoc", quickstart_spoc());
    spoc_default_ok += d.ok;
    spoc_quick_ok += q.ok;
    // Timing below a millisecond is noise on a shared machine: compare with a 1 ms floor.
    const double budget = kTimeRatio * std::max(p.wall_ms, 1.0);
    const bool fast = d.ok && q.ok && d.wall_ms <= budget && q.wall_ms <= budget;
    within += fast;
    fmt::print("{}: {} triangles; pinhole {:.1f} ms; spoc default {}; spoc quickstart {}{}\n", name,
               scene.triangle_count(), p.wall_ms,
               d.ok ? fmt::format("{:.1f} ms ({} drawn)", d.wall_ms, d.drawn) : "FAILED " + d.error,
               q.ok ? fmt::format("{:.1f} ms ({} drawn)", q.wall_ms, q.drawn) : "FAILED " + q.error,
               fast || !(d.ok && q.ok) ? "" : " [over 3x]");
    std::fflush(stdout);
  }
  fmt::print(
      "loaded {}, pinhole ok {}, spoc ok (defaults) {}, spoc ok (quickstart) {}, spoc within "
      "{}x the pinhole's time (both settings) {}\n",
      loaded, pinhole_ok, spoc_default_ok, spoc_quick_ok, kTimeRatio, within);
  return spoc_default_ok == pinhole_ok && spoc_quick_ok == pinhole_ok && within == pinhole_ok ? 0
                                                                                              : 1;
}

}  // namespace
}  // namespace occam

int main(int argc, char** argv) {
  const std::filesystem::path root = argc > 1 ? argv[1] : "/usr/share/assimp/models";
  const std::string only = argc > 2 ? argv[2] : "";
  try {
    return occam::walk(root, only);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "model_walk: %s\n", e.what());
    return 2;
  }
}
