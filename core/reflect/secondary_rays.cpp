#include "reflect/secondary_rays.h"

#include <cmath>
#include <optional>

#include "cameras/registry.h"
#include "groundtruth/embree_tracer.h"

namespace occam {
namespace {

struct SurfaceHit {
  double t;
  glm::dvec3 normal;
};

std::optional<SurfaceHit> hit_sphere(const Reflector& r, const glm::dvec3& o, const glm::dvec3& d) {
  const glm::dvec3 oc = o - r.center;
  const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - r.radius * r.radius;
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  if (t <= 0) return std::nullopt;
  return SurfaceHit{t, glm::normalize(o + t * d - r.center)};
}

// A square of side 2 * radius centred on `center`, facing `normal`.
std::optional<SurfaceHit> hit_plane(const Reflector& r, const glm::dvec3& o, const glm::dvec3& d) {
  const glm::dvec3 n = glm::normalize(r.normal);
  const double denom = glm::dot(n, d);
  if (std::abs(denom) < 1e-12) return std::nullopt;
  const double t = glm::dot(r.center - o, n) / denom;
  if (t <= 0) return std::nullopt;
  const glm::dvec3 offset = o + t * d - r.center;
  const glm::dvec3 in_plane = offset - glm::dot(offset, n) * n;
  const glm::dvec3 u = glm::normalize(glm::abs(n.y) < 0.9 ? glm::cross(n, glm::dvec3(0, 1, 0))
                                                          : glm::cross(n, glm::dvec3(1, 0, 0)));
  const glm::dvec3 v = glm::cross(n, u);
  if (std::abs(glm::dot(in_plane, u)) > r.radius || std::abs(glm::dot(in_plane, v)) > r.radius)
    return std::nullopt;
  return SurfaceHit{t, denom < 0 ? n : -n};
}

}  // namespace

std::unique_ptr<Camera<double>> eye_camera(const Eye& eye, int resolution) {
  ParamSet p(SourceLocation{"eye"});
  p.set("position", eye.position);
  p.set("look_at", eye.look_at);
  p.set("up", eye.up);
  p.set("fov_y_deg", eye.fov_y_deg);
  p.set("width", int64_t(resolution));
  p.set("height", int64_t(resolution));
  return make_camera<double>("pinhole", p);
}

Ray eye_pixel_ray(const Camera<double>& eye, uint32_t pixel) {
  const uint32_t width = uint32_t(eye.width());
  const RaySegment<double> seg =
      eye.ray({double(pixel % width) + 0.5, double(pixel / width) + 0.5}).segments[0];
  return {seg.at(0.0), glm::normalize(seg.per_depth)};
}

SecondaryRays make_secondary_rays(const Reflector& reflector, const Eye& eye, int resolution,
                                  SecondaryKind kind, double eta) {
  const auto camera = eye_camera(eye, resolution);

  std::unique_ptr<EmbreeTracer> mesh_tracer;
  if (reflector.shape == ReflectorShape::kMesh) {
    Scene s;
    s.objects.push_back({"reflector", reflector.mesh});
    mesh_tracer = std::make_unique<EmbreeTracer>(s);
  }
  SecondaryRays out;
  out.width = out.height = resolution;
  for (int y = 0; y < resolution; ++y)
    for (int x = 0; x < resolution; ++x) {
      const RaySegment<double> seg = camera->ray({x + 0.5, y + 0.5}).segments[0];
      const glm::dvec3 o = seg.at(0.0), d = glm::normalize(seg.per_depth);
      std::optional<SurfaceHit> hit;
      if (reflector.shape == ReflectorShape::kSphere)
        hit = hit_sphere(reflector, o, d);
      else if (reflector.shape == ReflectorShape::kPlane)
        hit = hit_plane(reflector, o, d);
      else if (const Hit h = mesh_tracer->trace(Ray{o, d}); h.hit()) {
        const glm::dvec3 n(h.normal);
        hit = SurfaceHit{h.t, glm::dot(n, d) < 0 ? n : -n};  // face the eye
      }
      if (!hit) continue;
      const glm::dvec3 point = o + hit->t * d;
      glm::dvec3 dir = kind == SecondaryKind::kReflect ? glm::reflect(d, hit->normal)
                                                       : glm::refract(d, hit->normal, eta);
      if (glm::length(dir) == 0.0) continue;  // no transmitted ray
      dir = glm::normalize(dir);
      // Start a hair off the surface, on the side the ray leaves to: a reflected ray along the
      // normal, a refracted one along itself, so at index 1 it stays on the eye ray's line.
      const double side = glm::dot(dir, hit->normal) >= 0 ? 1.0 : -1.0;
      const double gap = 1e-5 * std::max(1.0, glm::length(point));
      out.rays.push_back(
          {kind == SecondaryKind::kReflect ? point + side * gap * hit->normal : point + gap * dir,
           dir});
      out.pixel.push_back(uint32_t(y * resolution + x));
      out.surface_point.emplace_back(point);
      out.surface_normal.emplace_back(hit->normal);
    }
  return out;
}

}  // namespace occam
