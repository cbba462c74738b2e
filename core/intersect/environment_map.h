#pragma once
// The cube-map baselines: a cube of six 90-degree pinhole impostors from one centre (the
// reflector's, or a probe beside it). envmap looks it up by ray direction only, with no parallax:
// every ray is answered as if it started at the centre, which is exact for distant surroundings
// and wrong by the ray origin's offset for nearby objects. parallax_cube corrects the direction
// through a proxy of the object; distance_impostor searches the ray against the stored distances
// (intersect/cube_probe.h, shaders/common/cube_probes.glsl).
#include <array>
#include <memory>
#include <span>

#include "cameras/camera.h"
#include "impostor/impostor_image.h"
#include "intersect/cube_probe.h"
#include "intersect/method.h"
#include "math/ray.h"
#include "scene/scene.h"
#include "shaders/device_interface.h"

namespace occam {
namespace vk {
class Context;
}

class EnvironmentMap {
 public:
  // Captures the six faces on Vulkan at `resolution` squared each.
  EnvironmentMap(const vk::Context& context, const Scene& scene, const glm::dvec3& centre,
                 int resolution, double far_depth);

  // The answers of query.method (envmap by default); the batch returns its CPU ms.
  RayOutcome lookup(const Ray& ray, const CubeQuery& query = {}) const;
  double lookup(std::span<const Ray> rays, std::span<RayOutcome> out,
                const CubeQuery& query = {}) const;

  const glm::vec3& centre() const { return centre_; }
  int resolution() const { return resolution_; }
  const ImpostorImage& face(int i) const { return faces_[size_t(i)]; }
  const Camera<float>& face_camera(int i) const { return *cameras_[size_t(i)]; }
  // A texel id (face * resolution^2 + texel) back to its face and texel.
  const glm::vec4& colour(uint32_t id) const;
  const glm::vec4& normal(uint32_t id) const;
  uint32_t object(uint32_t id) const;
  double capture_ms() const { return capture_ms_; }

  // What the lookup reads, as envmap.comp's buffers hold it: the cube's block for `query`
  // (ray_count 0) and every face's depths, face after face (kEmptyDepth where empty).
  device::CubeBlock cube_block(const CubeQuery& query = {}) const;
  const std::vector<float>& face_depths() const { return face_depths_; }

 private:
  glm::vec3 centre_;
  int resolution_;
  std::array<ImpostorImage, 6> faces_;
  std::array<std::unique_ptr<Camera<float>>, 6> cameras_;
  double capture_ms_ = 0;
  device::CubeBlock cube_{};
  std::vector<float> face_depths_;
};

// The cube map as the experiments use it: centred on the scene's first reflector (moved by
// `probe_offset`), faces at half the depth impostor's resolution (six faces hold 1.5x its
// texels), depths out to well past the scene.
std::unique_ptr<EnvironmentMap> reflector_environment_map(const vk::Context& context,
                                                          const Scene& scene,
                                                          int impostor_resolution,
                                                          const glm::dvec3& probe_offset = {});

// Face order +x, -x, +y, -y, +z, -z (shaders/common/cube_lookup.glsl's cube_face).
glm::dvec3 cube_face_axis(int face);
glm::dvec3 cube_face_up(int face);

}  // namespace occam
