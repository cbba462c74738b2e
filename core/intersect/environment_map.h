#pragma once
// The environment-map baseline: a cube of six 90-degree pinhole impostors from the reflector's
// centre, looked up by ray direction only. No parallax: every ray is answered as if it started at
// the centre, which is exact for distant surroundings and wrong by the ray origin's offset for
// nearby objects.
#include <array>
#include <memory>
#include <span>

#include "cameras/camera.h"
#include "groundtruth/ray.h"
#include "impostor/impostor_image.h"
#include "intersect/method.h"
#include "scene/scene.h"

namespace occam {
namespace vk {
class Context;
}

class EnvironmentMap {
 public:
  // Captures the six faces on Vulkan at `resolution` squared each.
  EnvironmentMap(const vk::Context& context, const Scene& scene, const glm::dvec3& centre,
                 int resolution, double far_depth);

  RayOutcome lookup(const Ray& ray) const;
  double lookup(std::span<const Ray> rays, std::span<RayOutcome> out) const;  // CPU ms

  const glm::vec3& centre() const { return centre_; }
  int resolution() const { return resolution_; }
  const ImpostorImage& face(int i) const { return faces_[size_t(i)]; }
  const Camera<float>& face_camera(int i) const { return *cameras_[size_t(i)]; }
  // A texel id (face * resolution^2 + texel) back to its face and texel.
  const glm::vec4& colour(uint32_t id) const;
  const glm::vec4& normal(uint32_t id) const;
  uint32_t object(uint32_t id) const;
  double capture_ms() const { return capture_ms_; }

 private:
  glm::vec3 centre_;
  int resolution_;
  std::array<ImpostorImage, 6> faces_;
  std::array<std::unique_ptr<Camera<float>>, 6> cameras_;
  double capture_ms_ = 0;
};

// The baseline as the experiments use it: centred on the scene's first reflector, faces at half
// the depth impostor's resolution (six faces hold 1.5x its texels), depths out to well past the
// scene.
std::unique_ptr<EnvironmentMap> reflector_environment_map(const vk::Context& context,
                                                          const Scene& scene,
                                                          int impostor_resolution);

// Face order +x, -x, +y, -y, +z, -z: the face whose axis is the direction's largest component.
int cube_face(const glm::vec3& direction);
glm::dvec3 cube_face_axis(int face);
glm::dvec3 cube_face_up(int face);

}  // namespace occam
