// Intersection cost: rays per second for each method x impostor resolution x triangle count, on
// the CPU and on Vulkan, with Embree tracing the same rays against the real mesh in the same run.
// The rays are a mirror sphere's reflected rays around a bumpy sphere (the compare scene).
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <tuple>

#include "bench_scenes.h"
#include "capture/raster_capture.h"
#include "impostor/depth_pyramid.h"
#include "intersect/cpu_intersect.h"
#include "intersect/gpu_intersect.h"
#include "reflect/secondary_rays.h"
#include "render/compare_job.h"
#include "vk/context.h"

namespace occam::bench {
namespace {

// Everything one benchmark point needs, cached by (camera, triangles, resolution).
struct Setup {
  std::unique_ptr<Camera<float>> camera;
  ImpostorImage image;
  DepthPyramid pyramid;
  std::unique_ptr<ImpostorTarget> target;
  std::vector<Ray> rays;
  std::unique_ptr<GpuIntersector> gpu;
};

// The graph cameras benchmarked: the default graph (six frusta) and one bend (two frusta).
const char* graph_ops(const std::string& camera) {
  return camera == "graph_bend"
             ? "bend root point=[0, 0, -1] normal=[0, 0, 1] eye=[-0.34, 0.26, -2.1] -> beyond"
             : nullptr;
}

const Setup& setup(size_t triangles, int resolution, const std::string& variant = "pinhole") {
  static std::map<std::tuple<std::string, size_t, int>, std::unique_ptr<Setup>> cache;
  auto& slot = cache[{variant, triangles, resolution}];
  const std::string camera = variant.rfind("graph", 0) == 0 ? "graph" : variant;
  if (slot) return *slot;
  slot = std::make_unique<Setup>();
  const BenchScene& s = bench_scene(triangles);
  const CompareJob job;
  // The compare scene's eye and mirror, around this mesh (bounding radius ~1 at the origin).
  Scene aimed = compare_scene(job);
  slot->rays = make_secondary_rays(job.reflector, aimed.eye, 256, SecondaryKind::kReflect).rays;
  ParamSet params =
      place_camera_at(camera, job.reflector.center, s.scene.bounding_sphere(), resolution);
  if (const char* ops = graph_ops(variant)) params.set("ops", std::string(ops));
  slot->camera = make_camera<float>(camera, params);
  RasterCapture capture(*bench_context(), camera, resolution, resolution);
  slot->image = capture.capture(s.scene, *slot->camera);
  slot->pyramid = DepthPyramid(slot->image);
  slot->target = std::make_unique<ImpostorTarget>(
      ImpostorTarget{slot->image, slot->pyramid, *slot->camera, s.scene.bounding_sphere()});
  set_billboard_plane(*slot->target);
  slot->gpu = std::make_unique<GpuIntersector>(*bench_context(), *slot->target);
  return *slot;
}

// `camera`: pinhole, graph (its default graph) or graph_bend (see graph_ops).
void BM_Vulkan(benchmark::State& state, Method method, const char* camera = "pinhole") {
  if (!bench_context()) return state.SkipWithError("no Vulkan device");
  const Setup& s = setup(size_t(state.range(0)), int(state.range(1)), camera);
  std::vector<RayOutcome> out(s.rays.size());
  s.gpu->run(method, {}, s.rays, out);  // JIT
  for (auto _ : state) state.SetIterationTime(s.gpu->run(method, {}, s.rays, out).submit_ms * 1e-3);
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(s.rays.size()));
  state.SetLabel(bench_context()->device_name());
}

void BM_Cpu(benchmark::State& state, Method method, const char* camera = "pinhole") {
  if (!bench_context()) return state.SkipWithError("no Vulkan device (capture)");
  const Setup& s = setup(size_t(state.range(0)), int(state.range(1)), camera);
  std::vector<RayOutcome> out(s.rays.size());
  for (auto _ : state) benchmark::DoNotOptimize(intersect_cpu(method, *s.target, {}, s.rays, out));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(s.rays.size()));
}

void BM_EmbreeSameRays(benchmark::State& state) {
  if (!bench_context()) return state.SkipWithError("no Vulkan device (capture)");
  const BenchScene& b = bench_scene(size_t(state.range(0)));
  const Setup& s = setup(size_t(state.range(0)), int(state.range(1)));
  std::vector<Hit> hits(s.rays.size());
  for (auto _ : state) b.tracer->trace(s.rays, hits);
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(s.rays.size()));
}

void points(benchmark::internal::Benchmark* b) {
  for (int64_t tris : {10000, 100000, 1000000})
    for (int64_t res : {256, 512, 1024, 2048}) b->Args({tris, res});
  b->ArgNames({"tris", "res"})->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_EmbreeSameRays)->Apply(points)->UseRealTime();
BENCHMARK_CAPTURE(BM_Vulkan, hierarchical, Method::kHierarchical)->Apply(points)->UseManualTime();
BENCHMARK_CAPTURE(BM_Vulkan, curve, Method::kCurve)->Apply(points)->UseManualTime();
BENCHMARK_CAPTURE(BM_Vulkan, linear_binary, Method::kLinearBinary)->Apply(points)->UseManualTime();
BENCHMARK_CAPTURE(BM_Vulkan, dda, Method::kDda)->Apply(points)->UseManualTime();
BENCHMARK_CAPTURE(BM_Vulkan, billboard, Method::kBillboard)->Apply(points)->UseManualTime();
BENCHMARK_CAPTURE(BM_Cpu, hierarchical, Method::kHierarchical)->Apply(points)->UseRealTime();
BENCHMARK_CAPTURE(BM_Cpu, curve, Method::kCurve)->Apply(points)->UseRealTime();
BENCHMARK_CAPTURE(BM_Cpu, dda, Method::kDda)->Apply(points)->UseRealTime();
BENCHMARK_CAPTURE(BM_Vulkan, graph_curve, Method::kCurve, "graph")->Apply(points)->UseManualTime();
BENCHMARK_CAPTURE(BM_Vulkan, graph_dda, Method::kDda, "graph")->Apply(points)->UseManualTime();
BENCHMARK_CAPTURE(BM_Vulkan, graph_hierarchical, Method::kHierarchical, "graph")
    ->Apply(points)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_Vulkan, graph_bend_curve, Method::kCurve, "graph_bend")
    ->Apply(points)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_Vulkan, graph_bend_dda, Method::kDda, "graph_bend")
    ->Apply(points)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_Cpu, graph_curve, Method::kCurve, "graph")->Apply(points)->UseRealTime();
BENCHMARK_CAPTURE(BM_Cpu, graph_bend_curve, Method::kCurve, "graph_bend")
    ->Apply(points)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Cpu, graph_dda, Method::kDda, "graph")->Apply(points)->UseRealTime();

}  // namespace
}  // namespace occam::bench
