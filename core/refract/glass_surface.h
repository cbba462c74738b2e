#pragma once
// The surface of a solid refractor, as the exact refraction path sees it: the nearest crossing
// along a ray with its unit normal. Two kinds: a mesh traced by Embree (the real object as the
// impostors see it) and the exact surfaces procedural objects tessellate (closed forms in double).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "math/ray.h"
#include "scene/analytic_primitive.h"
#include "scene/triangle_mesh.h"

namespace occam {

struct GlassHit {
  double t;
  glm::dvec3 normal;  // unit; either orientation (the path orients it against the ray)
};

class GlassSurface {
 public:
  virtual ~GlassSurface() = default;
  // The nearest crossing with t in (ray.t_min, ray.t_max), or none.
  virtual std::optional<GlassHit> hit(const Ray& ray) const = 0;
  // What the surface is, for the tables: "analytic sphere", "analytic torus", "Embree mesh".
  virtual std::string truth_name() const = 0;
};

// A closed triangle mesh traced by Embree (its geometric, faceted normals).
std::unique_ptr<GlassSurface> mesh_glass(const TriangleMesh& mesh);
// Solids made of analytic primitives (scene/analytic_primitive.h), intersected in double.
std::unique_ptr<GlassSurface> analytic_glass(std::vector<AnalyticPrimitive> shapes);

}  // namespace occam
