#include "intersect/environment_map.h"

#include <chrono>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "cameras/registry.h"
#include "capture/raster_capture.h"

namespace occam {

int cube_face(const glm::vec3& d) {
  const glm::vec3 a = glm::abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x >= 0 ? 0 : 1;
  if (a.y >= a.z) return d.y >= 0 ? 2 : 3;
  return d.z >= 0 ? 4 : 5;
}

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
  }
}

std::unique_ptr<EnvironmentMap> reflector_environment_map(const vk::Context& context,
                                                          const Scene& scene,
                                                          int impostor_resolution) {
  const glm::dvec3 centre = scene.reflectors.at(0).center;
  return std::make_unique<EnvironmentMap>(context, scene, centre, impostor_resolution / 2,
                                          10.0 * (glm::length(centre) + 2.0));
}

RayOutcome EnvironmentMap::lookup(const Ray& ray) const {
  RayOutcome out;
  out.steps = 1;
  const glm::vec3 d = glm::normalize(glm::vec3(ray.direction));
  const int f = cube_face(d);
  const Camera<float>& cam = *cameras_[size_t(f)];
  // A point along the direction from the centre, one unit past near so it is in the domain.
  const auto ip = cam.project(centre_ + (cam.near_depth() + 1.0f) * d /
                                            glm::dot(d, glm::vec3(cube_face_axis(f))));
  if (!ip) {
    out.reason = EndReason::kOutsideDomain;
    return out;
  }
  const int x = std::clamp(int(ip->pixel.x), 0, resolution_ - 1),
            y = std::clamp(int(ip->pixel.y), 0, resolution_ - 1);
  const uint32_t texel = uint32_t(y * resolution_ + x);
  const ImpostorImage& face = faces_[size_t(f)];
  if (!face.covered(texel)) {
    out.reason = EndReason::kLeftImage;
    return out;
  }
  // Stored depth is z along the face axis; the looked-up point lies along d from the centre.
  const float distance = face.depth[texel] / glm::dot(d, glm::vec3(cube_face_axis(f)));
  out.position = centre_ + distance * d;
  out.t = glm::length(out.position - glm::vec3(ray.origin));
  out.texel = uint32_t(f) * uint32_t(resolution_ * resolution_) + texel;
  out.reason = EndReason::kHit;
  return out;
}

double EnvironmentMap::lookup(std::span<const Ray> rays, std::span<RayOutcome> out) const {
  const auto start = std::chrono::steady_clock::now();
  tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 1024),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i) out[i] = lookup(rays[i]);
                    });
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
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
