#include "groundtruth/analytic_tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <unsupported/Eigen/Polynomials>

namespace occam {
namespace {

struct LocalRay {
  glm::dvec3 o, d;  // d unit; t in world units of the original direction below
  double scale;     // |world direction|: local t = world t * scale
};

LocalRay to_local(const AnalyticPrimitive& s, const Ray& ray) {
  const glm::dmat4 from_world = glm::inverse(s.to_world);
  const glm::dvec3 o = glm::dvec3(from_world * glm::dvec4(ray.origin, 1.0));
  const glm::dvec3 d = glm::dvec3(from_world * glm::dvec4(ray.direction, 0.0));
  const double len = glm::length(d);
  return {o, d / len, len};
}

glm::dvec3 normal_to_world(const AnalyticPrimitive& s, const glm::dvec3& n) {
  return glm::normalize(glm::dvec3(s.to_world * glm::dvec4(n, 0.0)));
}

// The smallest root of a t^2 + 2 b t + c in (lo, hi), by the cancellation-free formulas.
std::optional<double> smallest_quadratic_root(double b, double c, double lo, double hi) {
  const double disc = b * b - c;
  if (disc < 0) return std::nullopt;
  const double q = -(b + std::copysign(std::sqrt(disc), b));
  double r0 = q, r1 = q != 0 ? c / q : 0.0;
  if (r0 > r1) std::swap(r0, r1);
  for (double r : {r0, r1})
    if (r > lo && r < hi) return r;
  return std::nullopt;
}

double torus_f(const glm::dvec3& p, double major, double minor) {
  const double q = std::sqrt(p.x * p.x + p.z * p.z) - major;
  return q * q + p.y * p.y - minor * minor;
}

std::optional<double> torus_root(const LocalRay& r, double major, double minor, double lo,
                                 double hi) {
  // |p|^2 + R^2 - r^2 = 2 R sqrt(x^2 + z^2), squared: a quartic in t along the unit direction.
  const glm::dvec3 o = r.o, d = r.d;
  const double od = glm::dot(o, d), oo = glm::dot(o, o);
  const double k = oo + major * major - minor * minor;
  const double fr = 4.0 * major * major;
  // (t^2 + 2 od t + k)^2 - fr ((ox + t dx)^2 + (oz + t dz)^2) = 0
  const double dxz = d.x * d.x + d.z * d.z, oxz = o.x * d.x + o.z * d.z,
               ooxz = o.x * o.x + o.z * o.z;
  Eigen::Matrix<double, 5, 1> c;  // increasing powers of t
  c << k * k - fr * ooxz, 4.0 * od * k - 2.0 * fr * oxz, 2.0 * k + 4.0 * od * od - fr * dxz,
      4.0 * od, 1.0;
  Eigen::PolynomialSolver<double, 4> solver;
  solver.compute(c);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& root : solver.roots()) {
    if (std::abs(root.imag()) > 1e-6 * std::max(1.0, std::abs(root.real()))) continue;
    double t = root.real();
    // Newton on the quartic: the companion-matrix roots carry its conditioning.
    for (int i = 0; i < 4; ++i) {
      const double f = (((c[4] * t + c[3]) * t + c[2]) * t + c[1]) * t + c[0];
      const double df = ((4.0 * c[4] * t + 3.0 * c[3]) * t + 2.0 * c[2]) * t + c[1];
      if (df == 0) break;
      t -= f / df;
    }
    if (t > lo && t < hi && t < best) best = t;
  }
  if (!std::isfinite(best)) return std::nullopt;
  return best;
}

}  // namespace

std::optional<AnalyticHit> intersect(const AnalyticPrimitive& s, const Ray& ray) {
  const LocalRay r = to_local(s, ray);
  if (!(r.scale > 0) || !std::isfinite(r.scale)) return std::nullopt;
  const double lo = ray.t_min * r.scale, hi = ray.t_max * r.scale;
  std::optional<double> t;
  glm::dvec3 n_local(0.0);
  switch (s.kind) {
    case AnalyticPrimitive::Kind::kSphere: {
      t = smallest_quadratic_root(glm::dot(r.o, r.d), glm::dot(r.o, r.o) - s.size.x * s.size.x, lo,
                                  hi);
      if (t) n_local = glm::normalize(r.o + *t * r.d);
      break;
    }
    case AnalyticPrimitive::Kind::kTorus: {
      t = torus_root(r, s.size.x, s.size.y, lo, hi);
      if (t) {
        const glm::dvec3 p = r.o + *t * r.d;
        const double rho = std::sqrt(p.x * p.x + p.z * p.z);
        const glm::dvec3 centre =
            rho > 0 ? glm::dvec3(p.x, 0, p.z) * (s.size.x / rho) : glm::dvec3(0);
        n_local = glm::normalize(p - centre);
      }
      break;
    }
    case AnalyticPrimitive::Kind::kBox: {
      double t0 = -std::numeric_limits<double>::infinity(), t1 = -t0;
      int axis0 = 0, axis1 = 0;
      for (int a = 0; a < 3; ++a) {
        if (r.d[a] == 0) {
          if (std::abs(r.o[a]) > s.size[a]) return std::nullopt;
          continue;
        }
        double ta = (-s.size[a] - r.o[a]) / r.d[a], tb = (s.size[a] - r.o[a]) / r.d[a];
        if (ta > tb) std::swap(ta, tb);
        if (ta > t0) t0 = ta, axis0 = a;
        if (tb < t1) t1 = tb, axis1 = a;
      }
      if (t0 > t1) return std::nullopt;
      const int axis = t0 > lo ? axis0 : axis1;
      if (t0 > lo && t0 < hi)
        t = t0;
      else if (t1 > lo && t1 < hi)
        t = t1;
      if (t) n_local[axis] = std::copysign(1.0, (r.o + *t * r.d)[axis]);
      break;
    }
  }
  if (!t) return std::nullopt;
  return AnalyticHit{*t / r.scale, normal_to_world(s, n_local)};
}

double implicit_value(const AnalyticPrimitive& s, const glm::dvec3& world) {
  const glm::dvec3 p = glm::dvec3(glm::inverse(s.to_world) * glm::dvec4(world, 1.0));
  switch (s.kind) {
    case AnalyticPrimitive::Kind::kSphere:
      return glm::length(p) - s.size.x;
    case AnalyticPrimitive::Kind::kTorus:
      return torus_f(p, s.size.x, s.size.y);
    case AnalyticPrimitive::Kind::kBox: {
      const glm::dvec3 q = glm::abs(p) - s.size;
      return glm::length(glm::max(q, 0.0)) + std::min(std::max({q.x, q.y, q.z}), 0.0);
    }
  }
  return 0;
}

Hit trace_analytic(const std::vector<AnalyticPrimitive>& shapes, const Ray& ray) {
  Hit best;
  for (uint32_t i = 0; i < shapes.size(); ++i)
    if (const auto h = intersect(shapes[i], ray); h && h->t < best.t) {
      best.t = h->t;
      best.object = 0;
      best.triangle = i;
      best.normal = glm::vec3(h->normal);
    }
  return best;
}

}  // namespace occam
