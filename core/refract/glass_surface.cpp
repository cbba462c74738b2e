#include "refract/glass_surface.h"

#include "groundtruth/analytic_tracer.h"
#include "groundtruth/embree_tracer.h"
#include "scene/scene.h"
#include "util/error.h"

namespace occam {
namespace {

class MeshGlass final : public GlassSurface {
 public:
  explicit MeshGlass(const TriangleMesh& mesh) {
    Scene scene;
    scene.objects.push_back({"glass", mesh});
    tracer_ = std::make_unique<EmbreeTracer>(scene);
  }
  std::optional<GlassHit> hit(const Ray& ray) const override {
    const Hit h = tracer_->trace(ray);
    if (!h.hit() || glm::length(h.normal) == 0.0f) return std::nullopt;
    return GlassHit{h.t, glm::dvec3(h.normal)};
  }
  std::string truth_name() const override { return "Embree mesh"; }

 private:
  std::unique_ptr<EmbreeTracer> tracer_;
};

class AnalyticGlass final : public GlassSurface {
 public:
  explicit AnalyticGlass(std::vector<AnalyticPrimitive> shapes) : shapes_(std::move(shapes)) {
    if (shapes_.empty()) throw Error("analytic glass needs at least one primitive");
  }
  std::optional<GlassHit> hit(const Ray& ray) const override {
    std::optional<GlassHit> best;
    for (const AnalyticPrimitive& s : shapes_)
      if (const auto h = intersect(s, ray); h && (!best || h->t < best->t))
        best = GlassHit{h->t, h->normal};
    return best;
  }
  std::string truth_name() const override {
    if (shapes_.size() > 1) return "analytic solid";
    switch (shapes_.front().kind) {
      case AnalyticPrimitive::Kind::kSphere:
        return "analytic sphere";
      case AnalyticPrimitive::Kind::kTorus:
        return "analytic torus";
      case AnalyticPrimitive::Kind::kBox:
        return "analytic box";
    }
    return "analytic solid";
  }

 private:
  std::vector<AnalyticPrimitive> shapes_;
};

}  // namespace

std::unique_ptr<GlassSurface> mesh_glass(const TriangleMesh& mesh) {
  mesh.validate();
  if (mesh.triangles.empty()) throw Error("mesh glass needs at least one triangle");
  return std::make_unique<MeshGlass>(mesh);
}

std::unique_ptr<GlassSurface> analytic_glass(std::vector<AnalyticPrimitive> shapes) {
  return std::make_unique<AnalyticGlass>(std::move(shapes));
}

}  // namespace occam
