#include "capture/adaptive_subdivision.h"

#include <unordered_map>

#include <fmt/format.h>

#include "util/error.h"

namespace occam {
namespace {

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
    const float length = glm::distance(pa, pb);
    const auto& qa = projected_[a];
    const auto& qb = projected_[b];
    const auto qm = camera_.project(0.5f * (pa + pb));
    // Worth splitting while the edge is longer than min_edge and, to first order, longer than a
    // fraction of a pixel: an edge that is sub-pixel locally yet far off linear straddles a
    // discontinuity of the projection (a SPOC's pole or hole), and splitting cannot fix it.
    const auto speed = length > 0 ? camera_.ray_speed(0.5f * (pa + pb), pb - pa) : std::nullopt;
    const bool long_enough =
        length > options_.min_edge && (!speed || *speed * length > options_.min_edge_px);
    // Wholly outside the domain: nothing to refine, the triangle is left out. Across its edge:
    // refine to localize the boundary.
    if (!qa && !qb && !qm) return {false, true, 0.0f};
    if (!qa || !qb || !qm) return {long_enough, !long_enough, 0.0f};
    const float error = glm::distance(qm->pixel, 0.5f * (qa->pixel + qb->pixel));
    const bool over = error > options_.max_error_px;
    return {over && long_enough, over && !long_enough, error};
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
    if (split >= 0) {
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
    out_.max_error_px = std::max(out_.max_error_px, worst);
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
