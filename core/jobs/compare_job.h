#pragma once
// Every intersection method on one scene: an object, a reflector near it and an eye. The impostor
// is captured once (raster on Vulkan by default), the reflector's secondary rays are answered by
// each method on the CPU and on Vulkan, and everything is measured against Embree.
#include <filesystem>
#include <string>
#include <vector>

#include "intersect/intersect_params.h"
#include "intersect/method.h"
#include "metrics/reflection_metrics.h"
#include "params/param.h"
#include "reflect/secondary_rays.h"
#include "scene/scene.h"

namespace occam {
namespace vk {
class Context;
}

// Every method but ssr, whose eye buffer a comparison does not capture.
std::vector<Method> compare_methods();

struct CompareJob {
  std::string mesh = "assimp:PLY/Wuson.ply";  // scaled to bounding radius 1 at the origin
  Reflector reflector{ReflectorShape::kSphere, {2.2, 0.0, 0.0}, 0.8, {0, 1, 0}, {}};
  // The eye looks at the reflector's point nearest the object, where the reflection is.
  Eye eye{{0.8, 1.5, 2.0}, {0, 0, 0}, {0, 1, 0}, 12.0};
  SecondaryKind kind = SecondaryKind::kReflect;
  std::string camera = "pinhole";
  ParamSet camera_params;  // overrides of the placement at the reflector's centre
  int impostor_resolution = 256;
  int eye_resolution = 256;
  bool exact_impostor =
      false;  // answer from the Embree-captured impostor instead of the raster one
  std::vector<Method> methods = compare_methods();
  IntersectParams params;
  std::filesystem::path out_dir = "results/compare";
};

struct TwinAgreement {
  std::string method;
  double hit_agreement = 0;      // fraction of rays with the same hit or miss on CPU and GPU
  size_t hit_disagreements = 0;  // rays with a hit on one side only
  double max_position_diff = 0;  // over rays both hit, bounding radii
  double p999_position_diff = 0;
};

struct CompareResult {
  std::vector<MethodMetrics> gpu, cpu;
  std::vector<TwinAgreement> twins;
  double capture_ms = 0, envmap_capture_ms = 0;
  size_t rays = 0, truth_hits = 0, hidden_truth_hits = 0, band_truth_hits = 0;
  std::filesystem::path table_md, table_csv, metrics_json;
};

// Builds the scene of a job: the mesh normalized to bounding radius 1 at the origin.
Scene compare_scene(const CompareJob& job);

CompareResult run_compare_job(const vk::Context& context, const CompareJob& job);

}  // namespace occam
