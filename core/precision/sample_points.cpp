#include "precision/sample_points.h"

#include <algorithm>
#include <cmath>

#include "precision/precision_report.h"

namespace occam {

glm::dvec3 random_unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  for (;;) {
    const glm::dvec3 v(n(rng), n(rng), n(rng));
    if (glm::length(v) > 1e-6) return glm::normalize(v);
  }
}

std::vector<PrecisionSample> ball_points(const glm::dvec3& center, double radius, size_t n,
                                         std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u;
  std::vector<PrecisionSample> out;
  for (size_t i = 0; i < n; ++i)
    out.push_back({center + random_unit_vector(rng) * (radius * std::cbrt(u(rng))),
                   random_unit_vector(rng), random_unit_vector(rng)});
  return out;
}

std::vector<PrecisionSample> depth_points(const Camera<double>& cam, size_t n, std::mt19937_64& rng,
                                          double lo, double hi) {
  std::uniform_real_distribution<double> u;
  const double a = std::log(lo > 0 ? lo : cam.near_depth());
  const double b = std::log(hi > 0 ? hi : cam.far_depth());
  std::vector<PrecisionSample> out;
  for (size_t tries = 0; out.size() < n && tries < 20 * n; ++tries) {
    const glm::dvec2 px(u(rng) * cam.width(), u(rng) * cam.height());
    if (const auto x = cam.unproject(px, std::exp(a + (b - a) * u(rng))))
      out.push_back({*x, random_unit_vector(rng), random_unit_vector(rng)});
  }
  return out;
}

std::vector<PrecisionSample> plane_points(const Camera<double>& cam, double offset, size_t n,
                                          std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u;
  std::vector<PrecisionSample> out;
  for (size_t tries = 0; out.size() < n && tries < 20 * n; ++tries) {
    const glm::dvec2 px(u(rng) * cam.width(), u(rng) * cam.height());
    const PixelRay<double> ray = cam.ray(px);
    for (int k = 0; k + 1 < ray.segment_count; ++k)
      for (double side : {-1.0, 1.0}) {
        const double boundary = ray.segments[size_t(k)].depth_end;
        if (const auto x = cam.unproject(px, boundary + side * offset * std::max(1.0, boundary)))
          out.push_back({*x, random_unit_vector(rng), random_unit_vector(rng)});
      }
  }
  return out;
}

double float_resolution_px(const Camera<double>& cam, const glm::dvec3& x, const glm::dvec3& eye) {
  const auto p = cam.project(x);
  if (!p) return 0;
  double speed = 0;
  for (int axis = 0; axis < 3; ++axis) {
    glm::dvec3 e(0.0);
    e[axis] = 1.0;
    speed = std::max(speed, cam.ray_speed(x, e).value_or(0.0));
  }
  const double half_ulp = 0x1p-24;
  const glm::dvec3 ax = glm::abs(x), ae = glm::abs(eye);
  return half_ulp * ((std::max({ax.x, ax.y, ax.z}) + std::max({ae.x, ae.y, ae.z})) * speed +
                     std::max(std::abs(p->pixel.x), std::abs(p->pixel.y)));
}

std::vector<PrecisionSample> pole_points(const HasImagePole<double>& camera, double offset,
                                         size_t n, std::mt19937_64& rng, bool in_threshold) {
  std::uniform_real_distribution<double> u;
  const auto& pinhole = camera.reference();
  std::vector<PrecisionSample> out;
  for (size_t tries = 0; out.size() < n && tries < 20 * n; ++tries) {
    const double phi = 2 * M_PI * u(rng);
    const double depth =
        pinhole.near_depth() + (pinhole.far_depth() - pinhole.near_depth()) * u(rng);
    double r = offset;
    if (in_threshold) {
      const auto pole = pinhole.unproject(camera.pole_pixel(), depth);
      // The reference pinhole's resolution: the SPOC has no image at its displaced pole.
      r *= pole ? std::abs(camera.displacement_px()) *
                      float_resolution_px(pinhole, *pole, pinhole.frame().eye) /
                      Float32Budget::kPixel
                : 0.0;
    }
    const glm::dvec2 px = camera.pole_pixel() + r * glm::dvec2(std::cos(phi), std::sin(phi));
    if (const auto x = pinhole.unproject(px, depth))
      out.push_back({*x, random_unit_vector(rng), random_unit_vector(rng)});
  }
  return out;
}

int deepest_piece(const Camera<double>& cam, const glm::dvec3& x) {
  if (cam.capture_passes() < 2) return -1;
  int found = -1;
  double best = 0;
  for (int i = 0; i < cam.capture_passes(); ++i) {
    double slack = 1e300;
    for (const glm::dvec4& b : cam.capture_piece_bounds(i)) {
      const double n = glm::length(glm::dvec3(b));
      if (n > 0) slack = std::min(slack, (glm::dot(glm::dvec3(b), x) + b.w) / n);
    }
    if (found < 0 || slack > best) {
      found = i;
      best = slack;
    }
  }
  return best >= 0 ? found : -1;
}

namespace {

// The piece the pixel's ray ends in: its point just before far.
int far_piece(const Camera<double>& cam, const glm::dvec2& px) {
  const double depth = cam.far_depth() - 1e-6 * (cam.far_depth() - cam.near_depth());
  const auto x = cam.unproject(px, depth);
  return x ? deepest_piece(cam, *x) : -1;
}

}  // namespace

std::vector<Seam> find_seams(const Camera<double>& cam, size_t n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u;
  std::vector<Seam> seams;
  if (cam.capture_passes() < 2) return seams;
  const auto random_pixel = [&] { return glm::dvec2(u(rng) * cam.width(), u(rng) * cam.height()); };
  for (size_t tries = 0; seams.size() < n && tries < 20 * n; ++tries) {
    glm::dvec2 a = random_pixel(), b = random_pixel();
    const int pa = far_piece(cam, a), pb = far_piece(cam, b);
    if (pa < 0 || pb < 0 || pa == pb) continue;
    const glm::dvec2 across = glm::normalize(b - a);
    // To 1e-10 px, well inside the smallest offset measured (1e-7 px).
    while (glm::length(b - a) > 1e-10) {
      const glm::dvec2 mid = 0.5 * (a + b);
      (far_piece(cam, mid) == pa ? a : b) = mid;
    }
    seams.push_back({0.5 * (a + b), across});
  }
  return seams;
}

std::vector<PrecisionSample> seam_points(const Camera<double>& cam, const std::vector<Seam>& seams,
                                         double offset, std::mt19937_64& rng, bool in_resolution,
                                         const glm::dvec3& eye) {
  std::uniform_real_distribution<double> u;
  std::vector<PrecisionSample> out;
  for (const Seam& seam : seams)
    for (double side : {-1.0, 1.0}) {
      const double depth = cam.near_depth() + (cam.far_depth() - cam.near_depth()) * u(rng);
      double px = offset;
      if (in_resolution) {
        const auto on = cam.unproject(seam.at, depth);
        px *= on ? float_resolution_px(cam, *on, eye) : 0.0;
      }
      if (const auto x = cam.unproject(seam.at + side * px * seam.across, depth))
        out.push_back({*x, random_unit_vector(rng), random_unit_vector(rng)});
    }
  return out;
}

}  // namespace occam
