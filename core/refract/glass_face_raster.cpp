#include "refract/glass_face_raster.h"

#include <fmt/format.h>

#include "capture/raster_capture.h"
#include "util/error.h"

namespace occam {
namespace {

// Points the normals of crossing `layer` out of the glass: against the texel's ray where it
// enters (even crossings), along it where it leaves. The ray's direction at the surface is the
// camera's, from two points of the texel's ray about its depth.
void orient_outward(ImpostorImage& image, const Camera<double>& camera, int layer) {
  for (size_t t = 0; t < image.size(); ++t) {
    if (!image.covered(t)) continue;
    const glm::dvec2 pixel(double(t % size_t(image.width)) + 0.5,
                           double(t / size_t(image.width)) + 0.5);
    const double depth = double(image.depth[t]);
    const auto a = camera.unproject(pixel, depth * (1.0 - 1e-4));
    const auto b = camera.unproject(pixel, depth * (1.0 + 1e-4));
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
  const ImpostorDescription description =
      glass_face_description(camera, bounds, eye, resolution, camera_params);
  std::vector<ImpostorCameras> cameras;
  for (int layer = 0; layer < captured; ++layer)
    cameras.push_back(place_impostor_cameras(description));
  RasterCapture raster(context, camera, cameras[0].f->width(), cameras[0].f->height());
  std::vector<ImpostorImage> images;
  for (int layer = 0; layer < captured; ++layer) {
    const Camera<float>& through = *cameras[size_t(layer)].f;
    images.push_back(layer == 0 ? raster.capture(scene, through)
                                : raster.capture_behind(scene, through, images.back()));
  }
  for (int layer = 0; layer < captured; layer += 2) {
    ImpostorImage& entering = images[size_t(layer)];
    const ImpostorImage& leaving = images[size_t(layer + 1)];
    for (size_t t = 0; t < entering.size(); ++t)
      if (!leaving.covered(t)) {
        entering.object[t] = ImpostorImage::kEmpty;
        entering.depth[t] = 0.0f;
      }
  }
  std::vector<std::unique_ptr<GlassFaceMap>> maps;
  for (int layer = 0; layer < layers; ++layer) {
    const size_t l = size_t(layer);
    orient_outward(images[l], *cameras[l].d, layer);
    maps.push_back(std::make_unique<GlassFaceMap>(std::move(cameras[l]), std::move(images[l]),
                                                  glass_face_search_bounds(bounds)));
  }
  return maps;
}

}  // namespace occam
