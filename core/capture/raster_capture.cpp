#include "capture/raster_capture.h"

#include <array>
#include <chrono>

#include <fmt/format.h>

#include "capture/adaptive_subdivision.h"
#include "shaders/device_interface.h"
#include "util/stopwatch.h"
#include "vk/buffer.h"
#include "vk/check.h"
#include "vk/compute_kernel.h"
#include "vk/context.h"
#include "vk/descriptors.h"
#include "vk/image.h"
#include "vk/shader_library.h"

namespace occam {
namespace {

// The impostor's attachments, in fragment-output order.
constexpr std::array<VkFormat, 4> kColourFormats = {
    VK_FORMAT_R32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT,
    VK_FORMAT_R32G32_UINT};
constexpr VkImageUsageFlags kAttachmentUsage =
    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

// One draw: `count` indices from `first`, through capture piece `piece` (the instance) or, with
// `instances` > 1, through pieces 0..instances-1.
struct PieceDraw {
  uint32_t first = 0, count = 0, piece = 0, instances = 1;
};

// Regroups the triangles piece by piece, keeping only those not wholly outside one of the
// piece's bounding planes; per-triangle data follows its triangle.
std::vector<PieceDraw> cull_per_piece(const Camera<float>& camera, TriangleMesh& mesh,
                                      std::vector<uint32_t>& objects,
                                      std::vector<uint32_t>& parents) {
  std::vector<glm::uvec3> triangles;
  std::vector<uint32_t> kept_objects, kept_parents;
  std::vector<PieceDraw> draws;
  std::vector<uint32_t> below(mesh.positions.size());  // per vertex: the planes it is outside
  for (int piece = 0; piece < camera.capture_passes(); ++piece) {
    const std::vector<glm::vec4> planes = camera.capture_piece_bounds(piece);
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      below[v] = 0;
      for (size_t k = 0; k < planes.size() && k < 32; ++k)
        if (glm::dot(glm::vec3(planes[k]), mesh.positions[v]) + planes[k].w < 0.0f)
          below[v] |= 1u << k;
    }
    PieceDraw d{uint32_t(triangles.size() * 3), 0, uint32_t(piece), 1};
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const glm::uvec3 tri = mesh.triangles[t];
      if (below[tri.x] & below[tri.y] & below[tri.z]) continue;  // all outside one plane
      triangles.push_back(tri);
      kept_objects.push_back(objects[t]);
      kept_parents.push_back(parents[t]);
    }
    d.count = uint32_t(triangles.size() * 3) - d.first;
    if (d.count > 0) draws.push_back(d);
  }
  mesh.triangles = std::move(triangles);
  objects = std::move(kept_objects);
  parents = std::move(kept_parents);
  return draws;
}

}  // namespace

struct RasterCapture::Impl {
  const vk::Context& context;
  std::string camera_name;
  uint32_t width, height;
  std::unique_ptr<vk::BufferDescriptorSet> descriptors;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  std::vector<std::unique_ptr<vk::Image2D>> colour;
  std::unique_ptr<vk::Image2D> depth;

  Impl(const vk::Context& c, std::string_view name, int w, int h)
      : context(c), camera_name(name), width(uint32_t(w)), height(uint32_t(h)) {}
  void create_layout();
  void build_pipeline();
  void begin_rendering(VkCommandBuffer cmd) const;
  void end_rendering(VkCommandBuffer cmd, const std::vector<vk::Buffer>& readback) const;
};

void RasterCapture::Impl::create_layout() {
  VkDevice device = context.device();
  std::vector<VkDescriptorType> types(device::kCaptureBindings, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  types[device::kCaptureCamera] = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
  descriptors = std::make_unique<vk::BufferDescriptorSet>(
      device, types, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);
  const VkDescriptorSetLayout set_layout = descriptors->layout();
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout_info.setLayoutCount = 1;
  layout_info.pSetLayouts = &set_layout;
  const VkPushConstantRange push{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(device::CapturePush)};
  layout_info.pushConstantRangeCount = 1;
  layout_info.pPushConstantRanges = &push;
  vk::check(vkCreatePipelineLayout(device, &layout_info, nullptr, &layout),
            "vkCreatePipelineLayout");
}

void RasterCapture::Impl::build_pipeline() {
  create_layout();
  VkDevice device = context.device();
  vk::ShaderModule vert(device, "capture.vert." + camera_name);
  vk::ShaderModule frag(device, "capture.frag." + camera_name);
  std::array<VkPipelineShaderStageCreateInfo, 2> stages{};
  stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
               nullptr,
               0,
               VK_SHADER_STAGE_VERTEX_BIT,
               vert.handle(),
               "main"};
  stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO,
               nullptr,
               0,
               VK_SHADER_STAGE_FRAGMENT_BIT,
               frag.handle(),
               "main"};

  VkVertexInputBindingDescription binding{0, sizeof(float) * 3, VK_VERTEX_INPUT_RATE_VERTEX};
  VkVertexInputAttributeDescription attribute{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0};
  VkPipelineVertexInputStateCreateInfo vertex_input{
      VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount = 1;
  vertex_input.pVertexBindingDescriptions = &binding;
  vertex_input.vertexAttributeDescriptionCount = 1;
  vertex_input.pVertexAttributeDescriptions = &attribute;
  VkPipelineInputAssemblyStateCreateInfo assembly{
      VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkViewport viewport{0.0f, 0.0f, float(width), float(height), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, {width, height}};
  VkPipelineViewportStateCreateInfo viewport_state{
      VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport_state.viewportCount = 1;
  viewport_state.pViewports = &viewport;
  viewport_state.scissorCount = 1;
  viewport_state.pScissors = &scissor;
  VkPipelineRasterizationStateCreateInfo raster{
      VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;  // impostors keep both sides; mesh winding is not reliable
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{
      VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth_state{
      VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth_state.depthTestEnable = VK_TRUE;
  depth_state.depthWriteEnable = VK_TRUE;
  depth_state.depthCompareOp = VK_COMPARE_OP_GREATER;  // reverse-Z: 1 at near
  std::array<VkPipelineColorBlendAttachmentState, kColourFormats.size()> blend{};
  for (auto& b : blend) b.colorWriteMask = 0xf;
  VkPipelineColorBlendStateCreateInfo blend_state{
      VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend_state.attachmentCount = uint32_t(blend.size());
  blend_state.pAttachments = blend.data();
  VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  rendering.colorAttachmentCount = uint32_t(kColourFormats.size());
  rendering.pColorAttachmentFormats = kColourFormats.data();
  rendering.depthAttachmentFormat = VK_FORMAT_D32_SFLOAT;

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
  info.stageCount = uint32_t(stages.size());
  info.pStages = stages.data();
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport_state;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth_state;
  info.pColorBlendState = &blend_state;
  info.layout = layout;
  vk::check(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline),
            "vkCreateGraphicsPipelines");
}

RasterCapture::RasterCapture(const vk::Context& context, std::string_view camera_name, int width,
                             int height)
    : impl_(std::make_unique<Impl>(context, camera_name, width, height)) {
  if (width <= 0 || height <= 0 || uint32_t(width) > context.limits().maxImageDimension2D ||
      uint32_t(height) > context.limits().maxImageDimension2D)
    throw Error(fmt::format("capture resolution {}x{} is outside the device's 1..{} range", width,
                            height, context.limits().maxImageDimension2D));
  {
    // lavapipe draws into the first small targets of a process several times slower until a
    // >=1024^2 colour+depth pair has existed (measured on Mesa 22.3's lavapipe).
    vk::Image2D warm_colour(context, 1024, 1024, VK_FORMAT_R32G32B32A32_SFLOAT, kAttachmentUsage);
    vk::Image2D warm_depth(context, 1024, 1024, VK_FORMAT_D32_SFLOAT,
                           VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
  }
  try {
    impl_->build_pipeline();
  } catch (...) {
    // The destructor does not run for a throwing constructor.
    if (impl_->layout) vkDestroyPipelineLayout(context.device(), impl_->layout, nullptr);
    throw;
  }
  for (VkFormat f : kColourFormats)
    impl_->colour.push_back(
        std::make_unique<vk::Image2D>(context, impl_->width, impl_->height, f, kAttachmentUsage));
  impl_->depth =
      std::make_unique<vk::Image2D>(context, impl_->width, impl_->height, VK_FORMAT_D32_SFLOAT,
                                    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
}

RasterCapture::~RasterCapture() {
  VkDevice device = impl_->context.device();
  if (impl_->pipeline) vkDestroyPipeline(device, impl_->pipeline, nullptr);
  if (impl_->layout) vkDestroyPipelineLayout(device, impl_->layout, nullptr);
}

ImpostorImage RasterCapture::capture(const Scene& scene, const Camera<float>& camera,
                                     CaptureTiming* timing, PieceDraws piece_draws,
                                     float max_error_px) {
  return draw(scene, camera, timing, piece_draws, max_error_px, nullptr);
}

ImpostorImage RasterCapture::capture_behind(const Scene& scene, const Camera<float>& camera,
                                            const ImpostorImage& layer, CaptureTiming* timing) {
  if (layer.width != int(impl_->width) || layer.height != int(impl_->height))
    throw Error(fmt::format("RasterCapture: a {}x{} layer to peel behind, expected {}x{}",
                            layer.width, layer.height, impl_->width, impl_->height));
  return draw(scene, camera, timing, PieceDraws::kCulledPerPiece, SubdivisionOptions{}.max_error_px,
              &layer);
}

namespace {

// The triangles as drawn: subdivided for a camera whose images of lines are not lines, regrouped
// per piece where pieces are culled, each with its object and the scene triangle it came from.
struct DrawList {
  TriangleMesh mesh;
  std::vector<uint32_t> objects, parents;
  std::vector<PieceDraw> draws;
  SubdivisionResult subdivided;
  double subdivide_ms = 0;
};

DrawList draw_list(const Scene& scene, const Camera<float>& camera, PieceDraws piece_draws,
                   float max_error_px, int resolution) {
  DrawList list;
  list.mesh = scene.merged_mesh();
  if (list.mesh.triangles.empty()) throw Error("RasterCapture: the scene has no triangles");
  list.objects = scene.object_of_triangle();
  list.parents.resize(list.mesh.triangles.size());
  for (uint32_t t = 0; t < list.parents.size(); ++t) list.parents[t] = t;
  if (!camera.caps().lines_image_to_lines) {
    const auto t0 = std::chrono::steady_clock::now();
    // Edges shorter than about a texel at the scene's scale are not split: only the
    // projection's singularities (a SPOC's pole) need that, and there splitting cannot converge.
    SubdivisionOptions options;
    options.max_error_px = max_error_px;
    options.min_edge = float(scene.bounding_sphere().radius / resolution);
    list.subdivided = subdivide_for_camera(list.mesh, camera, options);
    list.subdivide_ms = milliseconds_since(t0);
    list.mesh = std::move(list.subdivided.mesh);
    std::vector<uint32_t> parents = std::move(list.subdivided.parent), objects(parents.size());
    for (size_t t = 0; t < parents.size(); ++t) {
      parents[t] = list.parents[parents[t]];
      objects[t] = list.objects[parents[t]];
    }
    list.parents = std::move(parents);
    list.objects = std::move(objects);
  }
  list.draws = {
      {0, uint32_t(list.mesh.triangles.size() * 3), 0, uint32_t(camera.capture_passes())}};
  if (piece_draws == PieceDraws::kCulledPerPiece && camera.capture_passes() > 1)
    list.draws = cull_per_piece(camera, list.mesh, list.objects, list.parents);
  return list;
}

// The device buffers one draw reads, bound in the capture shaders' binding order.
struct CaptureBuffers {
  vk::Buffer camera, vertices, indices, normals, objects, parents, albedo, peel;
  std::array<const vk::Buffer*, device::kCaptureBindings> bound() const {
    std::array<const vk::Buffer*, device::kCaptureBindings> b{};
    b[device::kCaptureCamera] = &camera;
    b[device::kCaptureNormals] = &normals;
    b[device::kCaptureObjects] = &objects;
    b[device::kCaptureAlbedo] = &albedo;
    b[device::kCaptureParents] = &parents;
    b[device::kCapturePeel] = &peel;
    return b;
  }
};

template <typename T>
vk::Buffer storage_of(const vk::Context& ctx, const std::vector<T>& values) {
  return vk::Buffer::storage_from(ctx, std::span<const T>(values));
}

CaptureBuffers upload(const vk::Context& ctx, const Scene& scene, const Camera<float>& camera,
                      const DrawList& list, const ImpostorImage* behind) {
  const std::vector<std::byte> block = camera.pack_std140();
  vk::Buffer camera_buffer = vk::Buffer::uniform(ctx, block.size());
  camera_buffer.write(block.data(), block.size());
  std::vector<glm::vec4> albedo;
  for (const SceneObject& o : scene.objects) albedo.emplace_back(o.albedo, 1.0f);
  // Bound whether or not it is read: the shader declares it.
  const std::vector<float> no_layer(1, 0.0f);
  return {std::move(camera_buffer),
          storage_of(ctx, list.mesh.positions),
          storage_of(ctx, list.mesh.triangles),
          storage_of(ctx, list.mesh.face_normals()),
          storage_of(ctx, list.objects),
          storage_of(ctx, list.parents),
          storage_of(ctx, albedo),
          storage_of(ctx, behind ? behind->depth : no_layer)};
}

ImpostorImage image_from(int width, int height, const std::vector<vk::Buffer>& readback) {
  ImpostorImage out(width, height);
  const auto depth = readback[0].as<float>();
  const auto colour = readback[1].as<glm::vec4>();
  const auto normal = readback[2].as<glm::vec4>();
  const auto ids = readback[3].as<glm::uvec2>();
  for (size_t i = 0; i < out.size(); ++i) {
    out.object[i] = ids[i].x;
    if (ids[i].x == ImpostorImage::kEmpty) continue;
    out.depth[i] = depth[i];
    out.colour[i] = colour[i];
    out.normal[i] = normal[i];
    out.triangle[i] = ids[i].y;
  }
  return out;
}

}  // namespace

void RasterCapture::Impl::begin_rendering(VkCommandBuffer cmd) const {
  for (const auto& image : colour)
    vk::transition(cmd, *image, VK_IMAGE_LAYOUT_UNDEFINED,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  vk::transition(cmd, *depth, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL);
  std::array<VkRenderingAttachmentInfo, kColourFormats.size()> attachments{};
  for (size_t i = 0; i < attachments.size(); ++i) {
    attachments[i] = {VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    attachments[i].imageView = colour[i]->view();
    attachments[i].imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachments[i].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachments[i].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  }
  VkRenderingAttachmentInfo depth_attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth_attachment.imageView = depth->view();
  depth_attachment.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  depth_attachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth_attachment.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth_attachment.clearValue.depthStencil = {0.0f, 0};  // reverse-Z: 0 is the far end
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {width, height}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = uint32_t(attachments.size());
  rendering.pColorAttachments = attachments.data();
  rendering.pDepthAttachment = &depth_attachment;
  vkCmdBeginRendering(cmd, &rendering);
}

void RasterCapture::Impl::end_rendering(VkCommandBuffer cmd,
                                        const std::vector<vk::Buffer>& readback) const {
  vkCmdEndRendering(cmd);
  for (size_t i = 0; i < colour.size(); ++i) {
    vk::transition(cmd, *colour[i], VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    colour[i]->record_copy_to(cmd, readback[i]);
  }
  vk::record_full_barrier(cmd);
}

ImpostorImage RasterCapture::draw(const Scene& scene, const Camera<float>& camera,
                                  CaptureTiming* timing, PieceDraws piece_draws, float max_error_px,
                                  const ImpostorImage* behind) {
  const auto start = std::chrono::steady_clock::now();
  Impl& s = *impl_;
  if (camera.name() != s.camera_name || !camera.caps().raster_capture)
    throw Error(fmt::format("RasterCapture built for '{}' cannot capture camera '{}'",
                            s.camera_name, camera.name()));
  if (camera.width() != int(s.width) || camera.height() != int(s.height))
    throw Error("RasterCapture: camera resolution differs from the pipeline's");
  const DrawList list =
      draw_list(scene, camera, piece_draws, max_error_px, int(std::max(s.width, s.height)));
  const auto report = [&](double submit_ms) {
    if (!timing) return;
    timing->submit_ms = submit_ms;
    timing->subdivide_ms = list.subdivide_ms;
    timing->triangles_drawn = list.mesh.triangles.size();
    timing->triangles_dropped = list.subdivided.dropped;
    timing->max_edge_error_px = list.subdivided.max_error_px;
    timing->wall_ms = milliseconds_since(start);
  };
  if (list.mesh.triangles.empty()) {
    // Nothing left in the camera's domain (a triangle in a linear SPOC's hole): an empty
    // impostor, as a pinhole gives for a scene outside its frustum; the timing counts the drops.
    report(0.0);
    return ImpostorImage(int(s.width), int(s.height));
  }

  const vk::Context& ctx = s.context;
  const CaptureBuffers buffers = upload(ctx, scene, camera, list, behind);
  s.descriptors->update(buffers.bound());
  std::vector<vk::Buffer> readback;
  for (const auto& image : s.colour)
    readback.push_back(vk::Buffer::storage(ctx, image->texel_bytes() * s.width * s.height));

  const auto submit = std::chrono::steady_clock::now();
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    s.begin_rendering(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, s.pipeline);
    const VkDescriptorSet set = s.descriptors->set();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, s.layout, 0, 1, &set, 0, nullptr);
    const VkBuffer vb = buffers.vertices.handle();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    vkCmdBindIndexBuffer(cmd, buffers.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
    for (const PieceDraw& d : list.draws) {
      const device::CapturePush push{d.first / 3, behind ? s.width : 0u};
      vkCmdPushConstants(cmd, s.layout, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
      vkCmdDrawIndexed(cmd, d.count, d.instances, d.first, 0, d.piece);
    }
    s.end_rendering(cmd, readback);
  });
  const double submit_ms = milliseconds_since(submit);
  ImpostorImage out = image_from(int(s.width), int(s.height), readback);
  report(submit_ms);
  return out;
}

}  // namespace occam
