#include "intersect/gpu_intersect.h"

#include <array>
#include <chrono>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>

#include "intersect/environment_map.h"
#include "intersect/search_block.h"
#include "shaders/device_interface.h"
#include "util/stopwatch.h"
#include "vk/buffer.h"
#include "vk/compute_kernel.h"
#include "vk/context.h"

namespace occam {
namespace {

using device::CubeBlock;
using device::DeviceRay;
using device::PackedOutcome;
using device::SearchBlock;

// A batch's ray and outcome buffers, kept from run to run and grown to the largest batch: a fresh
// outcome buffer would have every dispatch first touch all its memory (page faults, on a CPU
// device such as lavapipe). Shrunk on request, after the few large batches of a timing.
struct BatchBuffers {
  vk::Buffer rays, outcomes;

  size_t capacity() const { return size_t(rays.size() / sizeof(DeviceRay)); }
  void fit(const vk::Context& ctx, size_t count) {
    if (capacity() < count) allocate(ctx, count);
  }
  void shrink(const vk::Context& ctx, size_t count) {
    if (capacity() > count) allocate(ctx, count);
  }

 private:
  void allocate(const vk::Context& ctx, size_t count) {
    rays = vk::Buffer();  // the old pair is freed before the new one is made
    outcomes = vk::Buffer();
    if (count == 0) return;
    rays = vk::Buffer::storage(ctx, count * sizeof(DeviceRay));
    outcomes = vk::Buffer::storage(ctx, count * sizeof(PackedOutcome));
  }
};

void pack_rays(std::span<const Ray> rays, const vk::Buffer& buffer) {
  const auto packed = buffer.as<DeviceRay>();
  for (size_t i = 0; i < rays.size(); ++i)
    packed[i] = {glm::vec4(glm::vec3(rays[i].origin), 0.0f),
                 glm::vec4(glm::vec3(rays[i].direction), 0.0f)};
}

void unpack_outcomes(const vk::Buffer& buffer, std::span<RayOutcome> out) {
  const auto v = buffer.as<PackedOutcome>();
  for (size_t i = 0; i < out.size(); ++i) {
    const glm::vec4 a = v[i].t_position;
    const glm::uvec4 b = v[i].texel_reason_steps;
    out[i] = {a.x, glm::vec3(a.y, a.z, a.w), b.x, EndReason(b.y), b.z, b.w};
  }
}

// Uploads rays, records one dispatch, reads outcomes back. `bind` lists the kernel's buffers given
// the ray and outcome buffers.
GpuRunTiming dispatch(
    const vk::Context& ctx, vk::ComputeKernel& kernel, BatchBuffers& batch,
    const std::function<std::vector<const vk::Buffer*>(const vk::Buffer&, const vk::Buffer&)>& bind,
    std::span<const Ray> rays, std::span<RayOutcome> out) {
  if (out.size() < rays.size()) throw Error("GPU intersection: outcome span shorter than ray span");
  if (rays.empty()) return {};
  const auto start = std::chrono::steady_clock::now();
  batch.fit(ctx, rays.size());
  pack_rays(rays, batch.rays);
  const std::vector<const vk::Buffer*> bound = bind(batch.rays, batch.outcomes);
  const size_t group = device::kRayKernelWorkgroupSize;
  const uint32_t groups = uint32_t((rays.size() + group - 1) / group);
  const auto submit = std::chrono::steady_clock::now();
  ctx.submit_and_wait([&](VkCommandBuffer cmd) { kernel.record(cmd, bound, groups); });
  const double submit_ms = milliseconds_since(submit);
  unpack_outcomes(batch.outcomes, out.first(rays.size()));
  GpuRunTiming timing;
  timing.submit_ms = submit_ms;
  timing.wall_ms = milliseconds_since(start);
  return timing;
}

// The descriptor types of a kernel with `count` bindings: storage buffers but for `uniforms`.
std::vector<VkDescriptorType> bindings(int count, std::initializer_list<int> uniforms) {
  std::vector<VkDescriptorType> types(size_t(count), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  for (int u : uniforms) types[size_t(u)] = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  return types;
}

}  // namespace

struct GpuIntersector::Impl {
  const vk::Context& context;
  const ImpostorTarget& target;
  vk::Buffer camera, depth, pyramid, search;
  BatchBuffers batch;
  // The camera's kernel specialized to each method run so far (and to how the camera is searched).
  std::map<Method, std::unique_ptr<vk::ComputeKernel>> kernels;

  Impl(const vk::Context& c, const ImpostorTarget& t) : context(c), target(t) {}

  // Built on the method's first run, which so also pays the driver's compile.
  vk::ComputeKernel& kernel(Method method) {
    std::unique_ptr<vk::ComputeKernel>& kernel = kernels[method];
    if (kernel) return *kernel;
    std::vector<vk::SpecializationConstant> constants =
        vk::numbered_constants(target.camera.shader_constants());
    if (constants.size() > size_t(device::kSearchMethodConstant))
      throw Error("camera '" + std::string(target.camera.name()) + "' declares " +
                  std::to_string(constants.size()) +
                  " shader constants, more than the search method's id leaves room for");
    constants.push_back({uint32_t(device::kSearchMethodConstant), uint32_t(method)});
    const CameraCaps caps = target.camera.caps();
    constants.push_back({uint32_t(device::kSearchWalkConstant), hierarchical_walk(caps)});
    constants.push_back({uint32_t(device::kSearchDepthIsWConstant), caps.depth_is_w ? 1u : 0u});
    kernel = std::make_unique<vk::ComputeKernel>(
        context, "intersect.comp." + std::string(target.camera.name()),
        bindings(device::kIntersectBindings, {device::kIntersectCamera, device::kIntersectSearch}),
        0, constants);
    return *kernel;
  }
};

GpuIntersector::GpuIntersector(const vk::Context& context, const ImpostorTarget& target)
    : impl_(std::make_unique<Impl>(context, target)) {
  if (target.pyramid.level_count() > device::kPyramidMaxLevels)
    throw Error("GPU intersection: the impostor's depth pyramid has " +
                std::to_string(target.pyramid.level_count()) + " levels, more than the kernels' " +
                std::to_string(device::kPyramidMaxLevels));
  Impl& s = *impl_;
  const std::vector<std::byte> block = target.camera.pack_std140();
  s.camera = vk::Buffer::uniform(context, block.size());
  s.camera.write(block.data(), block.size());
  std::vector<float> depth(target.image.size());
  for (size_t i = 0; i < depth.size(); ++i)
    depth[i] = target.image.covered(i) ? target.image.depth[i] : device::kEmptyDepth;
  s.depth = vk::Buffer::storage_from(context, std::span<const float>(depth));
  s.pyramid = vk::Buffer::storage_from(context, std::span<const glm::vec2>(target.pyramid.min_max));
  s.search = vk::Buffer::uniform(context, sizeof(SearchBlock));
}

GpuIntersector::~GpuIntersector() = default;

GpuRunTiming GpuIntersector::run(Method method, const IntersectParams& params,
                                 std::span<const Ray> rays, std::span<RayOutcome> out) {
  Impl& s = *impl_;
  std::string why;
  if (!answers_from_impostor(method))
    throw Error(std::string(method_name(method)) +
                " answers from its own cube map or the eye's buffer, not from a depth impostor "
                "(searched_as gives ssr's search)");
  if (!method_supports(method, s.target.camera.caps(), &why))
    throw Error(std::string(method_name(method)) + ": " + why);
  SearchBlock block{};
  block.ray_count = uint32_t(rays.size());
  fill_search_block(s.target, params, block);
  s.search.write(&block, sizeof block);
  return dispatch(
      s.context, s.kernel(method), s.batch,
      [&](const vk::Buffer& in, const vk::Buffer& outcomes) {
        std::vector<const vk::Buffer*> b(device::kIntersectBindings);
        b[device::kIntersectCamera] = &s.camera;
        b[device::kIntersectDepth] = &s.depth;
        b[device::kIntersectPyramid] = &s.pyramid;
        b[device::kIntersectRays] = &in;
        b[device::kIntersectOutcomes] = &outcomes;
        b[device::kIntersectSearch] = &s.search;
        return b;
      },
      rays, out);
}

void GpuIntersector::shrink_batch_buffers(size_t rays) {
  impl_->batch.shrink(impl_->context, rays);
}

size_t GpuIntersector::batch_capacity() const {
  return impl_->batch.capacity();
}

struct GpuEnvironmentMap::Impl {
  const vk::Context& context;
  CubeBlock block{};  // the map's, with the query of the last run
  vk::Buffer depth, cube;
  BatchBuffers batch;
  vk::ComputeKernel kernel;

  explicit Impl(const vk::Context& c)
      : context(c),
        kernel(c, "envmap.comp", bindings(device::kEnvmapBindings, {device::kEnvmapCube})) {}
};

GpuEnvironmentMap::GpuEnvironmentMap(const vk::Context& context, const EnvironmentMap& map)
    : impl_(std::make_unique<Impl>(context)) {
  impl_->depth = vk::Buffer::storage_from(context, std::span<const float>(map.face_depths()));
  impl_->cube = vk::Buffer::uniform(context, sizeof(CubeBlock));
  impl_->block = map.cube_block();
}

GpuEnvironmentMap::~GpuEnvironmentMap() = default;

GpuRunTiming GpuEnvironmentMap::run(std::span<const Ray> rays, std::span<RayOutcome> out,
                                    const CubeQuery& query) {
  Impl& s = *impl_;
  s.block.ray_count = glm::uvec4(uint32_t(rays.size()), 0, 0, 0);
  fill_cube_query(query, s.block);
  s.cube.write(&s.block, sizeof s.block);
  return dispatch(
      s.context, s.kernel, s.batch,
      [&](const vk::Buffer& in, const vk::Buffer& outcomes) {
        std::vector<const vk::Buffer*> b(device::kEnvmapBindings);
        b[device::kEnvmapDepth] = &s.depth;
        b[device::kEnvmapRays] = &in;
        b[device::kEnvmapOutcomes] = &outcomes;
        b[device::kEnvmapCube] = &s.cube;
        return b;
      },
      rays, out);
}

void GpuEnvironmentMap::shrink_batch_buffers(size_t rays) {
  impl_->batch.shrink(impl_->context, rays);
}

size_t GpuEnvironmentMap::batch_capacity() const {
  return impl_->batch.capacity();
}

}  // namespace occam
