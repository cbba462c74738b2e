// Intersection cost: rays per second for each method x impostor camera x impostor resolution x
// triangle count, on the CPU and on Vulkan, with Embree tracing the same rays against the real
// mesh in the same run. The mesh is a real one uniformly subdivided to each triangle count
// (bench_scenes.h: the same surface at every count, not copies) and its impostors are captured
// exactly through Embree. The rays are the compare scene's mirror sphere's reflected rays around
// it, from an eye of OCCAM_BENCH_EYE pixels square (default 256: about 20k rays; 2048 gives over
// 1M, where one dispatch's fixed cost no longer counts). Counters per row: rays, the mesh's actual
// triangle count, steps and cells (texels and pyramid cells read) per ray, the impostor's bytes on
// the device (depths and pyramid) and, for Embree, the bytes its BVH and buffers hold.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <map>
#include <span>
#include <string>
#include <tuple>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "bench_scenes.h"
#include "impostor/impostor.h"
#include "intersect/cpu_intersect.h"
#include "intersect/gpu_intersect.h"
#include "jobs/compare_job.h"
#include "reflect/secondary_rays.h"
#include "vk/context.h"

namespace occam::bench {
namespace {

// Everything one benchmark point needs, cached by (camera, triangles, resolution).
struct Setup {
  Impostor impostor;
  std::span<const Ray> rays;  // shared_rays()
  std::unique_ptr<GpuIntersector> gpu;
};

// The graph cameras benchmarked: the default graph (six frusta) and one bend (two frusta).
const char* graph_ops(const std::string& camera) {
  return camera == "graph_bend"
             ? "bend root point=[0, 0, -1] normal=[0, 0, 1] eye=[-0.34, 0.26, -2.1] -> beyond"
             : nullptr;
}

int eye_resolution() {
  const char* text = std::getenv("OCCAM_BENCH_EYE");
  const int value = text ? std::atoi(text) : 256;
  return value > 0 ? value : 256;
}

// The bytes the Vulkan search reads: one float depth per texel and a (min, max) per pyramid cell.
double impostor_bytes(const Setup& s) {
  return double(s.impostor.image().size() * sizeof(float) +
                s.impostor.pyramid().min_max.size() * sizeof(glm::vec2));
}

// Per-ray means of the last batch's steps and cells, the impostor's size and the mesh's actual
// triangle count.
void set_counters(benchmark::State& state, const Setup& s, const std::vector<RayOutcome>& out) {
  double steps = 0, cells = 0;
  for (const RayOutcome& o : out) {
    steps += o.steps;
    cells += o.cells;
  }
  const double n = double(std::max<size_t>(1, out.size()));
  state.counters["rays"] = double(out.size());
  state.counters["steps_per_ray"] = steps / n;
  state.counters["cells_per_ray"] = cells / n;
  state.counters["impostor_bytes"] = impostor_bytes(s);
  state.counters["triangles"] = double(bench_scene(size_t(state.range(0))).scene.triangle_count());
}

// The compare scene's eye and mirror, around any bench mesh (bounding radius ~1 at the origin):
// one ray set for every row, so that rows compare the same rays.
const std::vector<Ray>& shared_rays() {
  static const std::vector<Ray> rays = [] {
    const CompareJob job;
    const Scene aimed = compare_scene(job);
    return make_secondary_rays(job.reflector, aimed.eye, eye_resolution(), SecondaryKind::kReflect)
        .rays;
  }();
  return rays;
}

const Setup& setup(size_t triangles, int resolution, const std::string& variant = "pinhole") {
  // The context first, so that it outlives the cached intersectors (statics end in reverse).
  vk::Context* context = bench_context();
  static std::map<std::tuple<std::string, size_t, int>, std::unique_ptr<Setup>> cache;
  auto& slot = cache[{variant, triangles, resolution}];
  const std::string camera = variant.rfind("graph", 0) == 0 ? "graph" : variant;
  if (slot) return *slot;
  const BenchScene& s = bench_scene(triangles);
  const CompareJob job;
  // Captured exactly (Embree): the same impostor of the same surface at every triangle count,
  // and no raster buffer limit (lavapipe's 128 MiB storage buffers stop at about 8M triangles).
  ImpostorDescription description(camera, s.scene.bounding_sphere(),
                                  ImpostorPlacement::at(job.reflector.center), resolution,
                                  CapturePath::kExact);
  if (const char* ops = graph_ops(variant)) description.camera_params.set("ops", std::string(ops));
  slot = std::make_unique<Setup>(
      Setup{capture_impostor(description, s.scene, {context, s.tracer.get()}), shared_rays()});
  if (context) slot->gpu = std::make_unique<GpuIntersector>(*context, slot->impostor.target());
  return *slot;
}

// `camera`: pinhole, spoc (its defaults), graph (its default graph) or graph_bend (see graph_ops).
void BM_Vulkan(benchmark::State& state, Method method, const char* camera = "pinhole") {
  if (!bench_context()) return state.SkipWithError("no Vulkan device");
  const Setup& s = setup(size_t(state.range(0)), int(state.range(1)), camera);
  std::vector<RayOutcome> out(s.rays.size());
  s.gpu->run(method, {}, s.rays, out);  // JIT
  for (auto _ : state) state.SetIterationTime(s.gpu->run(method, {}, s.rays, out).submit_ms * 1e-3);
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(s.rays.size()));
  set_counters(state, s, out);
  state.SetLabel(bench_context()->device_name());
}

void BM_Cpu(benchmark::State& state, Method method, const char* camera = "pinhole") {
  const Setup& s = setup(size_t(state.range(0)), int(state.range(1)), camera);
  std::vector<RayOutcome> out(s.rays.size());
  for (auto _ : state)
    benchmark::DoNotOptimize(intersect_cpu(method, s.impostor.target(), {}, s.rays, out));
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(s.rays.size()));
  set_counters(state, s, out);
}

// The same search through the camera contract, a virtual call per probe, threaded as intersect_cpu
// is: what the search compiled for the camera's class (intersect/kernel_search.h) saves.
void BM_CpuThroughContract(benchmark::State& state, Method method, const char* camera = "pinhole") {
  const Setup& s = setup(size_t(state.range(0)), int(state.range(1)), camera);
  std::vector<RayOutcome> out(s.rays.size());
  const std::span<RayOutcome> answers(out);
  for (auto _ : state)
    tbb::parallel_for(tbb::blocked_range<size_t>(0, s.rays.size(), 256),
                      [&](const tbb::blocked_range<size_t>& r) {
                        intersect_cpu_through_contract(method, s.impostor.target(), {},
                                                       s.rays.subspan(r.begin(), r.size()),
                                                       answers.subspan(r.begin(), r.size()));
                      });
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(s.rays.size()));
  set_counters(state, s, out);
}

void BM_EmbreeSameRays(benchmark::State& state) {
  const BenchScene& b = bench_scene(size_t(state.range(0)));
  const Setup& s = setup(size_t(state.range(0)), int(state.range(1)));
  std::vector<Hit> hits(s.rays.size());
  for (auto _ : state) b.tracer->trace(s.rays, hits);
  state.SetItemsProcessed(int64_t(state.iterations()) * int64_t(s.rays.size()));
  state.counters["rays"] = double(s.rays.size());
  state.counters["bvh_bytes"] = double(b.tracer->device_bytes());
  state.counters["triangles"] = double(b.scene.triangle_count());
}

void points(benchmark::internal::Benchmark* b) {
  for (int64_t tris : {10000, 100000, 1000000, 10000000})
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
BENCHMARK_CAPTURE(BM_Cpu, graph_hierarchical, Method::kHierarchical, "graph")
    ->Apply(points)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Vulkan, spoc_hierarchical, Method::kHierarchical, "spoc")
    ->Apply(points)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_Vulkan, spoc_curve, Method::kCurve, "spoc")->Apply(points)->UseManualTime();
BENCHMARK_CAPTURE(BM_Vulkan, spoc_linear_binary, Method::kLinearBinary, "spoc")
    ->Apply(points)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_Vulkan, spoc_billboard, Method::kBillboard, "spoc")
    ->Apply(points)
    ->UseManualTime();
BENCHMARK_CAPTURE(BM_Cpu, spoc_hierarchical, Method::kHierarchical, "spoc")
    ->Apply(points)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_Cpu, spoc_curve, Method::kCurve, "spoc")->Apply(points)->UseRealTime();
BENCHMARK_CAPTURE(BM_CpuThroughContract, hierarchical, Method::kHierarchical)
    ->Apply(points)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_CpuThroughContract, spoc_hierarchical, Method::kHierarchical, "spoc")
    ->Apply(points)
    ->UseRealTime();

}  // namespace
}  // namespace occam::bench
