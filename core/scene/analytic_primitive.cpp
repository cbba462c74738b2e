#include "scene/analytic_primitive.h"

#include "scene/procedural.h"

namespace occam {

TriangleMesh tessellate(const AnalyticPrimitive& shape, int level) {
  TriangleMesh mesh;
  switch (shape.kind) {
    case AnalyticPrimitive::Kind::kSphere:
      mesh = make_sphere(shape.size.x, 2 * level, level);
      break;
    case AnalyticPrimitive::Kind::kTorus:
      mesh = make_torus(shape.size.x, shape.size.y, (8 * level) / 3, level);
      break;
    case AnalyticPrimitive::Kind::kBox:
      mesh = make_box(shape.size, level);
      break;
  }
  if (shape.to_world != glm::dmat4(1.0)) mesh.transform(shape.to_world);
  return mesh;
}

}  // namespace occam
