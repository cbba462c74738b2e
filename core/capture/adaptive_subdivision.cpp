#include "capture/adaptive_subdivision.h"

#include <algorithm>
#include <unordered_map>

#include <fmt/format.h>

#include "util/error.h"

namespace occam {
namespace {

// Twice the area over the longest edge squared below which a triangle counts as flat: a few
// float ulps, reached only by triangles that subdivision has halved some twenty times.
constexpr float kFlat = 1e-6f;

struct EdgeVerdict {
  bool split = false;
  bool bad = false;  // over the bound but too short to split, or not projectable
  float error = 0;
};

class Subdivider {
 public:
  Subdivider(const TriangleMesh& mesh, const Camera<float>& camera,
             const SubdivisionOptions& options)
      : camera_(camera), options_(options) {
    out_.mesh.name = mesh.name + " (subdivided)";
    out_.mesh.positions = mesh.positions;
    for (const glm::vec3& p : mesh.positions) projected_.push_back(camera_.project(p));
  }

  SubdivisionResult run(const TriangleMesh& mesh) {
    std::vector<std::pair<glm::uvec3, uint32_t>> stack;
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t) {
      stack.push_back({mesh.triangles[t], t});
      while (!stack.empty()) {
        const auto [tri, parent] = stack.back();
        stack.pop_back();
        process(tri, parent, stack);
      }
    }
    return std::move(out_);
  }

 private:
  EdgeVerdict judge(uint32_t a, uint32_t b) {
    const glm::vec3 pa = out_.mesh.positions[a], pb = out_.mesh.positions[b];
    const glm::vec3 pm = 0.5f * (pa + pb);
    const auto& qa = projected_[a];
    const auto& qb = projected_[b];
    const auto qm = camera_.project(pm);
    // Wholly outside the domain: nothing to refine, the triangle is left out.
    if (!qa && !qb && !qm) return {false, true, 0.0f};
    float error = 0;
    if (qa && qb && qm) {
      // Where the rasterizer draws the edge's world midpoint: it interpolates 1/w affinely in
      // the image, with w the depth (subdivided cameras' clip positions carry w = depth), which
      // puts the midpoint at the w-weighted mean. A straight image foreshortened by perspective
      // is then no error.
      const glm::vec2 drawn =
          (qa->depth * qa->pixel + qb->depth * qb->pixel) / (qa->depth + qb->depth);
      error = glm::distance(qm->pixel, drawn);
      if (error <= options_.max_error_px) return {false, false, error};
    }
    // Worth splitting while the edge is, to first order, longer than a fraction of a pixel: an
    // edge that is sub-pixel locally yet far off linear straddles a discontinuity of the
    // projection (a SPOC's pole or hole), and splitting cannot fix it. The speed is taken where
    // the edge is in the domain, so an edge across the domain's boundary is refined to that
    // fraction of a pixel too, not to min_edge.
    const float length = glm::distance(pa, pb);
    std::optional<float> speed;
    if (length > 0)
      for (const glm::vec3& x : {pm, pa, pb})
        if (!speed) speed = camera_.ray_speed(x, pb - pa);
    const bool long_enough =
        length > options_.min_edge && (!speed || *speed * length > options_.min_edge_px);
    // Over the bound, or across the domain's edge (refined to localize the boundary).
    return {long_enough, !long_enough, error};
  }

  // A triangle flat to float precision covers no texel, and splitting it only copies its
  // vertices (midpoints are shared by index, not by position), so the copies would multiply
  // without end: it is drawn as it is.
  bool flat(const glm::uvec3& tri) const {
    const glm::vec3 p0 = out_.mesh.positions[tri.x], p1 = out_.mesh.positions[tri.y],
                    p2 = out_.mesh.positions[tri.z];
    const float longest =
        std::max({glm::distance(p0, p1), glm::distance(p1, p2), glm::distance(p2, p0)});
    return glm::length(glm::cross(p1 - p0, p2 - p0)) <= kFlat * longest * longest;
  }

  uint32_t midpoint(uint32_t a, uint32_t b) {
    const uint64_t key = (uint64_t(std::min(a, b)) << 32) | std::max(a, b);
    auto [it, inserted] = midpoints_.try_emplace(key, uint32_t(out_.mesh.positions.size()));
    if (inserted) {
      const glm::vec3 m = 0.5f * (out_.mesh.positions[a] + out_.mesh.positions[b]);
      out_.mesh.positions.push_back(m);
      projected_.push_back(camera_.project(m));
    }
    return it->second;
  }

  void process(const glm::uvec3& tri, uint32_t parent,
               std::vector<std::pair<glm::uvec3, uint32_t>>& stack) {
    float worst = 0;
    bool bad = false;
    // Split the longest of the edges that need it: halving the same short edge again and again
    // grows slivers whose long edges then all need splitting.
    int split = -1;
    float split_length = 0;
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = tri[e], b = tri[(e + 1) % 3];
      const EdgeVerdict v = judge(a, b);
      const float length = glm::distance(out_.mesh.positions[a], out_.mesh.positions[b]);
      if (v.split && length > split_length) {
        split = e;
        split_length = length;
      }
      bad |= v.bad;
      worst = std::max(worst, v.error);
    }
    const bool is_flat = flat(tri);
    if (split >= 0 && !is_flat) {
      const uint32_t a = tri[split], b = tri[(split + 1) % 3], c = tri[(split + 2) % 3];
      const uint32_t m = midpoint(a, b);
      stack.push_back({glm::uvec3(a, m, c), parent});
      stack.push_back({glm::uvec3(m, b, c), parent});
      return;
    }
    if (bad || !projected_[tri.x] || !projected_[tri.y] || !projected_[tri.z]) {
      ++out_.dropped;
      return;
    }
    if (out_.mesh.triangles.size() >= options_.max_triangles)
      throw Error(fmt::format(
          "adaptive subdivision for camera '{}' passed {} triangles; raise max_error_px or "
          "lower the resolution",
          camera_.name(), options_.max_triangles));
    out_.mesh.triangles.push_back(tri);
    out_.parent.push_back(parent);
    if (!is_flat) out_.max_error_px = std::max(out_.max_error_px, worst);
  }

  const Camera<float>& camera_;
  const SubdivisionOptions& options_;
  SubdivisionResult out_;
  std::vector<std::optional<ImagePoint<float>>> projected_;
  std::unordered_map<uint64_t, uint32_t> midpoints_;
};

}  // namespace

SubdivisionResult subdivide_for_camera(const TriangleMesh& mesh, const Camera<float>& camera,
                                       const SubdivisionOptions& options) {
  Subdivider s(mesh, camera, options);
  return s.run(mesh);
}

}  // namespace occam
