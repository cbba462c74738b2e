#pragma once
// The first end-to-end job: one mesh, one camera, captured twice (raster on Vulkan, exact through
// Embree), written as EXR and PNG, and compared texel by texel.
#include <filesystem>
#include <string>

#include "metrics/impostor_compare.h"
#include "params/param.h"

namespace occam {
namespace vk {
class Context;
}

struct RenderJob {
  std::string mesh = "assimp:PLY/Wuson.ply";
  std::string camera = "pinhole";
  SourceLocation camera_where{"--camera"};
  ParamSet camera_params;  // overrides of the default placement
  int resolution = 256;
  glm::dvec3 view_from{0.3, 0.35, 1.0};  // direction from the object's centre to the camera
  std::filesystem::path out_dir = "results/render";
};

struct RenderResult {
  ImpostorAgreement agreement;
  size_t triangles = 0;
  int width = 0, height = 0;
  double raster_capture_ms = 0, raster_wall_ms = 0, exact_ms = 0, embree_build_ms = 0;
  size_t triangles_drawn = 0,
         triangles_dropped = 0;  // after adaptive subdivision (non-linear cameras)
  double subdivide_ms = 0;
  std::filesystem::path raster_exr, exact_exr, metrics_json;
};

RenderResult run_render_job(const vk::Context& context, const RenderJob& job);

// A short human summary of a result, for the terminal.
std::string summarize(const RenderResult& result);

}  // namespace occam
