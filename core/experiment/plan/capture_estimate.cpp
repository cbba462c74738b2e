#include "experiment/plan/capture_estimate.h"

#include <algorithm>
#include <cmath>

namespace occam {

std::optional<double> screen_motion_texels(const Camera<double>& camera,
                                           const std::vector<glm::dvec3>& then,
                                           const std::vector<glm::dvec3>& now) {
  double largest = 0;
  for (size_t i = 0; i < std::min(then.size(), now.size()); ++i) {
    const auto a = camera.project(then[i]);
    const auto b = camera.project(now[i]);
    if (!a || !b) return std::nullopt;
    const double d = glm::distance(glm::dvec2(a->pixel), glm::dvec2(b->pixel));
    if (!std::isfinite(d)) return std::nullopt;
    largest = std::max(largest, d);
  }
  return largest;
}

void plan_on_error_captures(
    std::vector<Frame>& frames, double threshold,
    const std::function<std::vector<glm::dvec3>(size_t)>& vertices_at,
    const std::function<std::unique_ptr<Camera<double>>(size_t)>& camera_at) {
  if (frames.empty()) return;
  size_t last = 0;
  std::unique_ptr<Camera<double>> camera = camera_at(0);
  std::vector<glm::dvec3> captured = vertices_at(0);
  frames[0].capture_frame = 0;
  frames[0].capture_motion_texels = 0.0;
  for (size_t f = 1; f < frames.size(); ++f) {
    const std::optional<double> moved = screen_motion_texels(*camera, captured, vertices_at(f));
    frames[f].capture_motion_texels = moved;
    if (!moved || *moved > threshold) {
      last = f;
      camera = camera_at(f);
      captured = vertices_at(f);
    }
    frames[f].capture_frame = last;
  }
}

void plan_on_error(
    std::vector<Frame>& frames, double threshold, const BoundingSphere& bounds,
    const std::vector<glm::dvec3>& vertices, const std::vector<glm::dvec3>& normals,
    const std::function<std::unique_ptr<Camera<double>>(const BoundingSphere&)>& place) {
  std::vector<glm::dvec3> sample, sample_normals;
  const size_t stride = std::max<size_t>(1, vertices.size() / 64);
  for (size_t i = 0; i < vertices.size(); i += stride) {
    sample.push_back(vertices[i]);
    sample_normals.push_back(normals.at(i));
  }
  const auto vertices_at = [&](size_t f) {
    std::vector<glm::dvec3> moved;
    for (size_t i = 0; i < sample.size(); ++i) {
      const glm::dvec3 v =
          wobbled_position(frames[f].wobble, sample[i], sample_normals[i], frames[f].wobble_frame);
      moved.emplace_back(frames[f].pose * glm::dvec4(v, 1.0));
    }
    return moved;
  };
  const auto camera_at = [&](size_t f) {
    BoundingSphere moved = bounds;
    moved.center = glm::dvec3(frames[f].pose * glm::dvec4(bounds.center, 1.0));
    return place(moved);
  };
  plan_on_error_captures(frames, threshold, vertices_at, camera_at);
}

}  // namespace occam
