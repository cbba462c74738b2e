#include "intersect/environment_map.h"

#include <chrono>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "cameras/registry.h"
#include "capture/raster_capture.h"
#include "shaders/device_dialect.h"
#include "util/stopwatch.h"

namespace occam {
namespace device_math {

// The kernel's lookups (shaders/common/cube_lookup.glsl, cube_probes.glsl) over the map's block
// and depths.
struct CubeLookup {
  OCCAM_DIALECT_TYPES(float)
  const device::CubeBlock& cube;
  const std::vector<float>& depths;
  real face_depth(uint texel) const { return depths[texel]; }
#include "shaders/common/cube_lookup.glsl"
#include "shaders/common/cube_probes.glsl"
};

}  // namespace device_math

namespace {

// The farthest distance from the centre a face's texel stores: its depth over the smallest z
// of a unit direction in the texel, at the texel's corner farthest from the face's axis.
float farthest_stored_distance(const std::vector<float>& depths, int resolution) {
  float reach = 0;
  const size_t face_texels = size_t(resolution) * size_t(resolution);
  for (size_t i = 0; i < depths.size(); ++i) {
    if (depths[i] < 0) continue;
    const size_t texel = i % face_texels;
    const auto corner = [&](size_t p) {
      const double lo = 2.0 * double(p) / resolution - 1.0, hi = lo + 2.0 / resolution;
      return std::max(std::abs(lo), std::abs(hi));
    };
    const double x = corner(texel % size_t(resolution)), y = corner(texel / size_t(resolution));
    reach = std::max(reach, float(depths[i] * std::sqrt(1.0 + x * x + y * y)));
  }
  return reach;
}

}  // namespace

glm::dvec3 cube_face_axis(int face) {
  static const glm::dvec3 axes[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                     {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  return axes[face];
}

glm::dvec3 cube_face_up(int face) {
  return face == 2 || face == 3 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
}

EnvironmentMap::EnvironmentMap(const vk::Context& context, const Scene& scene,
                               const glm::dvec3& centre, int resolution, double far_depth)
    : centre_(centre), resolution_(resolution) {
  RasterCapture capture(context, "pinhole", resolution, resolution);
  for (int f = 0; f < 6; ++f) {
    ParamSet p(SourceLocation{"environment map"});
    p.set("position", centre);
    p.set("look_at", centre + cube_face_axis(f));
    p.set("up", cube_face_up(f));
    p.set("fov_y_deg", 90.0);
    p.set("width", int64_t(resolution));
    p.set("height", int64_t(resolution));
    p.set("near", 1e-3 * far_depth);
    p.set("far", far_depth);
    cameras_[size_t(f)] = make_camera<float>("pinhole", p);
    CaptureTiming timing;
    faces_[size_t(f)] = capture.capture(scene, *cameras_[size_t(f)], &timing);
    capture_ms_ += timing.submit_ms;
    // The face's axes, from the block its pinhole gives the kernels.
    device::PinholeBlock face_block;
    const std::vector<std::byte> bytes = cameras_[size_t(f)]->pack_std140();
    std::memcpy(&face_block, bytes.data(), sizeof face_block);
    cube_.right[f] = face_block.right_far;
    cube_.down[f] = face_block.down;
    cube_.forward[f] = face_block.forward;
    const ImpostorImage& face = faces_[size_t(f)];
    for (size_t i = 0; i < face.size(); ++i)
      face_depths_.push_back(face.covered(i) ? face.depth[i] : device::kEmptyDepth);
  }
  cube_.centre_resolution = glm::vec4(centre_, float(resolution_));
  for (int f = 0; f < 6; ++f) cube_.right[f].w = cube_.down[f].w = cube_.forward[f].w = 0;
  // A little past the farthest stored distance, so that distance_impostor's march ends behind
  // every stored surface despite float rounding.
  cube_.reach = glm::vec4(1.001f * farthest_stored_distance(face_depths_, resolution_), 0, 0, 0);
}

device::CubeBlock EnvironmentMap::cube_block(const CubeQuery& query) const {
  device::CubeBlock block = cube_;
  fill_cube_query(query, block);
  return block;
}

std::unique_ptr<EnvironmentMap> reflector_environment_map(const vk::Context& context,
                                                          const Scene& scene,
                                                          int impostor_resolution,
                                                          const glm::dvec3& probe_offset) {
  const glm::dvec3 centre = scene.reflectors.at(0).center + probe_offset;
  return std::make_unique<EnvironmentMap>(context, scene, centre, impostor_resolution / 2,
                                          10.0 * (glm::length(centre) + 2.0));
}

namespace {

RayOutcome answer(device_math::CubeLookup cube, const Ray& ray) {
  const device_math::CubeLookup::CubeAnswer a =
      cube.cube_answer(glm::vec3(ray.origin), glm::normalize(glm::vec3(ray.direction)));
  return {a.t, a.position, a.texel, EndReason(a.reason), a.steps};
}

}  // namespace

RayOutcome EnvironmentMap::lookup(const Ray& ray, const CubeQuery& query) const {
  const device::CubeBlock block = cube_block(query);
  return answer({block, face_depths_}, ray);
}

double EnvironmentMap::lookup(std::span<const Ray> rays, std::span<RayOutcome> out,
                              const CubeQuery& query) const {
  const auto start = std::chrono::steady_clock::now();
  const device::CubeBlock block = cube_block(query);
  const device_math::CubeLookup cube{block, face_depths_};
  tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 1024),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i) out[i] = answer(cube, rays[i]);
                    });
  return milliseconds_since(start);
}

const glm::vec4& EnvironmentMap::colour(uint32_t id) const {
  const uint32_t n = uint32_t(resolution_ * resolution_);
  return faces_[id / n].colour[id % n];
}
const glm::vec4& EnvironmentMap::normal(uint32_t id) const {
  const uint32_t n = uint32_t(resolution_ * resolution_);
  return faces_[id / n].normal[id % n];
}
uint32_t EnvironmentMap::object(uint32_t id) const {
  const uint32_t n = uint32_t(resolution_ * resolution_);
  return faces_[id / n].object[id % n];
}

}  // namespace occam
