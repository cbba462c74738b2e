#include "reflect/glass_face_raster.h"

#include <fmt/format.h>

#include "capture/raster_capture.h"
#include "util/error.h"

namespace occam {
namespace {

// Points the normals of crossing `layer` out of the glass: against the texel's ray where it
// enters (even crossings), along it where it leaves. The ray's direction at the surface is the
// camera's, from two points of the texel's ray about its depth.
void orient_outward(GlassFaceMap& m, int layer) {
  ImpostorImage& image = m.image;
  for (size_t t = 0; t < image.size(); ++t) {
    if (!image.covered(t)) continue;
    const glm::dvec2 pixel(double(t % size_t(image.width)) + 0.5,
                           double(t / size_t(image.width)) + 0.5);
    const double depth = double(image.depth[t]);
    const auto a = m.camera_d->unproject(pixel, depth * (1.0 - 1e-4));
    const auto b = m.camera_d->unproject(pixel, depth * (1.0 + 1e-4));
    if (!a || !b) continue;
    const glm::dvec3 n(glm::vec3(image.normal[t]));
    const bool along = glm::dot(n, *b - *a) > 0;
    if (along != (layer % 2 == 1)) image.normal[t] = -image.normal[t];
    image.normal[t].w = 0.0f;
  }
}

}  // namespace

std::vector<std::unique_ptr<GlassFaceMap>> raster_glass_faces(const vk::Context& context,
                                                              const TriangleMesh& glass,
                                                              const BoundingSphere& bounds,
                                                              const glm::dvec3& eye, int resolution,
                                                              int layers, std::string_view camera,
                                                              const ParamSet& camera_params) {
  if (layers < 1) throw Error(fmt::format("{} glass face layers (expected >= 1)", layers));
  Scene scene;
  scene.objects.push_back({"glass", glass});
  // An entering crossing is kept only where its exit is captured too.
  const int captured = layers + (layers % 2);
  std::vector<std::unique_ptr<GlassFaceMap>> maps;
  for (int layer = 0; layer < captured; ++layer) {
    auto m = placed_glass_face_map(camera, bounds, eye, resolution, camera_params);
    maps.push_back(std::move(m));
  }
  RasterCapture raster(context, camera, maps[0]->camera_f->width(), maps[0]->camera_f->height());
  for (int layer = 0; layer < captured; ++layer) {
    GlassFaceMap& m = *maps[size_t(layer)];
    m.image = layer == 0
                  ? raster.capture(scene, *m.camera_f)
                  : raster.capture_behind(scene, *m.camera_f, maps[size_t(layer - 1)]->image);
  }
  for (int layer = 0; layer < captured; layer += 2) {
    ImpostorImage& entering = maps[size_t(layer)]->image;
    const ImpostorImage& leaving = maps[size_t(layer + 1)]->image;
    for (size_t t = 0; t < entering.size(); ++t)
      if (!leaving.covered(t)) {
        entering.object[t] = ImpostorImage::kEmpty;
        entering.depth[t] = 0.0f;
      }
  }
  maps.resize(size_t(layers));
  for (int layer = 0; layer < layers; ++layer) {
    orient_outward(*maps[size_t(layer)], layer);
    finish_glass_face_map(*maps[size_t(layer)], bounds);
  }
  return maps;
}

}  // namespace occam
