#include "impostor/eye_buffer.h"

#include <algorithm>

#include "refract/refraction_rays.h"

namespace occam {

Impostor capture_eye_buffer(const Scene& scene, const Eye& eye, int resolution,
                            const BoundingSphere& search_bounds, const CaptureTools& tools,
                            CaptureTiming* timing) {
  Scene drawn = scene;
  for (const Reflector& r : scene.reflectors)
    if (r.shape != ReflectorShape::kPlane) drawn.objects.push_back({"reflector", glass_mesh(r)});
  const BoundingSphere all = drawn.bounding_sphere();
  const double reach = glm::distance(eye.position, all.center);
  ImpostorDescription d("pinhole", search_bounds, ImpostorPlacement::at(eye.position), resolution);
  d.camera_params.set("look_at", eye.look_at);
  d.camera_params.set("up", eye.up);
  d.camera_params.set("fov_y_deg", eye.fov_y_deg);
  d.camera_params.set("near", std::max(1e-4 * all.radius, reach - 1.01 * all.radius));
  d.camera_params.set("far", reach + 1.01 * all.radius);
  return capture_impostor(d, drawn, tools, timing);
}

}  // namespace occam
