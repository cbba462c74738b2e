#include "reflect/reflector_setup.h"

#include <cmath>
#include <map>
#include <memory>
#include <mutex>

#include <fmt/format.h>

#include "scene/object_source.h"
#include "scene/procedural.h"
#include "util/error.h"

namespace occam {

namespace {

bool built_in_shape(std::string_view shape) {
  return shape == "sphere" || shape == "plane" || shape == "torus";
}

// Planning and every stage of a sweep build the reflector again: its mesh is read once.
const TriangleMesh& reflector_object(const std::string& object, const SourceLocation& where) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const TriangleMesh>> loaded;
  {
    const std::lock_guard lock(mutex);
    if (auto found = loaded.find(object); found != loaded.end()) return *found->second;
  }
  auto mesh = std::make_shared<const TriangleMesh>(load_object(object, where));
  const std::lock_guard lock(mutex);
  return *loaded.emplace(object, std::move(mesh)).first->second;
}

}  // namespace

void check_reflector(const std::string& shape, const SourceLocation& where) {
  if (!built_in_shape(shape))
    check_object(shape, where, "scene.reflector", "\"sphere\", \"plane\", \"torus\", ");
}

Reflector make_reflector(std::string_view shape, const glm::dvec3& center, double radius,
                         const SourceLocation& where) {
  Reflector r;
  r.center = center;
  r.radius = radius;
  if (shape == "plane") {
    r.shape = ReflectorShape::kPlane;
    r.normal = glm::normalize(-center);
  } else if (shape == "torus") {
    const AnalyticPrimitive torus = *smooth_reflector(shape, center, radius);
    r.shape = ReflectorShape::kMesh;
    r.mesh = make_torus(torus.size.x, torus.size.y, 96, 32);
    r.mesh.transform(torus.to_world);
  } else if (!built_in_shape(shape)) {
    r.shape = ReflectorShape::kMesh;
    r.mesh = reflector_object(std::string(shape), where);  // bounding radius 1 at the origin
    r.mesh.transform(make_transform(center, {1, 0, 0}, 0.0, radius));
  }
  return r;
}

std::optional<AnalyticPrimitive> smooth_reflector(std::string_view shape, const glm::dvec3& center,
                                                  double radius) {
  AnalyticPrimitive s;
  if (shape == "sphere") {
    s.size = glm::dvec3(radius);
    s.to_world = make_transform(center, {1, 0, 0}, 0.0, 1.0);
    return s;
  }
  if (shape != "torus") return std::nullopt;
  // Tilted about x so that an eye beside it sees through the hole and across the tube twice.
  s.kind = AnalyticPrimitive::Kind::kTorus;
  s.size = {radius, 0.35 * radius, 0.0};
  s.to_world = make_transform(center, {1, 0, 0}, 60.0, 1.0);
  return s;
}

glm::dvec3 default_eye(std::string_view shape) {
  // The plane faces the object, so an eye beside it sees part of the object's mirror image; the
  // torus's tube passes close to the object, its reflection a strip seen best from above.
  if (shape == "plane") return {1.0, 0.5, 1.2};
  if (shape == "torus") return {-0.5, 1.2, 2.5};
  return {0.8, 1.5, 2.0};
}

glm::dvec3 default_refraction_eye() {
  return {5.0, 0.35, 0.25};
}

glm::dvec3 specular_point(const Reflector& r, const glm::dvec3& eye,
                          const glm::dvec3& object_centre) {
  if (r.shape == ReflectorShape::kPlane) {
    // Where the line from the eye to the object's mirror image crosses the plane; with the eye
    // and the object on opposite sides there is none, and the centre is as good as any point.
    const glm::dvec3 n = glm::normalize(r.normal);
    const glm::dvec3 image = object_centre - 2.0 * glm::dot(object_centre - r.center, n) * n;
    const double denom = glm::dot(image - eye, n);
    if (glm::dot(eye - r.center, n) * glm::dot(object_centre - r.center, n) <= 0 ||
        std::abs(denom) < 1e-12)
      return r.center;
    return eye + (glm::dot(r.center - eye, n) / denom) * (image - eye);
  }
  if (r.shape == ReflectorShape::kMesh) {
    // The face centre whose normal best bisects the directions to the eye and the object, among
    // faces turned toward both (occlusion by the reflector itself is ignored).
    glm::dvec3 best = r.center;
    double best_cos = -2.0;
    for (const glm::uvec3& tri : r.mesh.triangles) {
      const glm::dvec3 a(r.mesh.positions[tri.x]), b(r.mesh.positions[tri.y]),
          c(r.mesh.positions[tri.z]);
      const glm::dvec3 centre = (a + b + c) / 3.0, cross = glm::cross(b - a, c - a);
      if (glm::length(cross) == 0.0) continue;
      glm::dvec3 n = glm::normalize(cross);
      const glm::dvec3 to_eye = glm::normalize(eye - centre),
                       to_object = glm::normalize(object_centre - centre);
      if (glm::dot(n, to_eye) < 0) n = -n;
      if (glm::dot(n, to_object) <= 0) continue;
      const double cos = glm::dot(n, glm::normalize(to_eye + to_object));
      if (cos > best_cos) {
        best_cos = cos;
        best = centre;
      }
    }
    return best;
  }
  return sphere_specular_point(r.center, r.radius, eye, object_centre);
}

glm::dvec3 sphere_specular_point(const glm::dvec3& centre, double radius, const glm::dvec3& eye,
                                 const glm::dvec3& object_centre) {
  // The point lies on the great circle through the eye and the object, on the arc between the
  // directions to them: angle 0 faces the object, angle `phi` the eye. The residual is positive
  // at one end and negative at the other, so bisection brackets the root however the eye is
  // placed.
  const glm::dvec3 to_object = object_centre - centre, to_eye = eye - centre;
  if (glm::length(to_object) <= radius || glm::length(to_eye) <= radius)
    throw Error(
        fmt::format("no specular point: the eye [{}, {}, {}] or the object's centre lies "
                    "inside the reflector sphere (radius {})",
                    eye.x, eye.y, eye.z, radius));
  const glm::dvec3 u = glm::normalize(to_object);
  const glm::dvec3 across = to_eye - glm::dot(to_eye, u) * u;
  const double phi = std::atan2(glm::length(across), glm::dot(to_eye, u));
  if (glm::length(across) <= 1e-12 * glm::length(to_eye)) {
    if (phi > 1.0) throw Error("no specular point: the object lies straight behind the sphere");
    return centre + radius * u;  // eye and object on one line: the point facing both
  }
  const glm::dvec3 v = glm::normalize(across);
  const auto point = [&](double a) {
    return centre + radius * (std::cos(a) * u + std::sin(a) * v);
  };
  // The signed angle from the normal to a direction, in the u-v plane: the residual, the sum of
  // the angles to the eye and to the object, is continuous on the arc (a direction turns
  // opposite to the normal only for the eye's or the object's antipode, beyond the arc).
  const glm::dvec3 w = glm::cross(u, v);
  const auto angle = [&](const glm::dvec3& n, const glm::dvec3& d) {
    return std::atan2(glm::dot(glm::cross(n, d), w), glm::dot(n, d));
  };
  const auto residual = [&](double a) {
    const glm::dvec3 p = point(a), n = (p - centre) / radius;
    return angle(n, eye - p) + angle(n, object_centre - p);
  };
  double lo = 0.0, hi = phi;  // residual(lo) > 0 > residual(hi)
  if (!(residual(lo) > 0.0 && residual(hi) < 0.0))
    throw Error("no specular point: the reflection residual does not change sign on the arc");
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0.0 ? lo : hi) = mid;
  }
  if (!(hi - lo <= 1e-12)) throw Error("no specular point: the bisection did not converge");
  const glm::dvec3 p = point(0.5 * (lo + hi));
  return p;
}

}  // namespace occam
