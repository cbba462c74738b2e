// The owning impostor (impostor/impostor.h): built from a description, it holds every part its
// target refers to, keeps them in place when moved, and captures what the parts assembled by
// hand (placement, the two cameras, capture, pyramid, target) captured.
#include <gtest/gtest.h>

#include "cameras/registry.h"
#include "capture/exact_capture.h"
#include "groundtruth/embree_tracer.h"
#include "impostor/impostor.h"
#include "impostor/placement.h"
#include "intersect/cpu_intersect.h"
#include "scene/procedural.h"
#include "support/error_of.h"
#include "support/gpu.h"

namespace occam {
namespace {

Scene sphere_scene() {
  Scene scene;
  scene.objects.push_back({"sphere", make_sphere(1.0, 96, 48)});
  return scene;
}

constexpr glm::dvec3 kEye{0.3, 0.2, 3.0};

// Rays from beside the impostor camera at the sphere's front, in a grid across its disc.
std::vector<Ray> rays_at_the_front() {
  std::vector<Ray> rays;
  const glm::dvec3 origin = kEye + glm::dvec3(0.05, -0.04, 0.0);
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j) {
      const glm::dvec3 aim(0.08 * i, 0.08 * j, 0.0);
      rays.push_back({origin, glm::normalize(aim - origin)});
    }
  return rays;
}

// Everything the impostor is built from lives in this scope only.
Impostor impostor_of_a_gone_scene(const std::string& camera) {
  const Scene scene = sphere_scene();
  const EmbreeTracer tracer(scene);
  const ImpostorDescription description(camera, scene.bounding_sphere(),
                                        ImpostorPlacement::at(kEye), 96, CapturePath::kExact);
  return capture_impostor(description, scene, {.tracer = &tracer});
}

TEST(Impostor, OwnsItsPartsAfterItsInputsAreGone) {
  Impostor impostor = impostor_of_a_gone_scene("pinhole");
  const ImpostorTarget& target = impostor.target();
  EXPECT_EQ(&target.image, &impostor.image());
  EXPECT_EQ(&target.pyramid, &impostor.pyramid());
  EXPECT_EQ(&target.camera, &impostor.camera_f());
  // A GpuIntersector keeps the target by reference: moving the impostor must not move it.
  const Impostor moved = std::move(impostor);
  EXPECT_EQ(&moved.target(), &target);
  const std::vector<Ray> rays = rays_at_the_front();
  for (Method m : {Method::kLinearBinary, Method::kCurve, Method::kHierarchical}) {
    size_t hits = 0;
    for (const Ray& ray : rays) {
      const RayOutcome o = intersect_cpu(m, moved.target(), {}, ray);
      if (!o.hit()) continue;
      ++hits;
      // On the unit sphere: the tessellation's chords and a texel's footprint apart.
      EXPECT_NEAR(glm::length(glm::dvec3(o.position)), 1.0, 0.02) << method_name(m);
    }
    EXPECT_EQ(hits, rays.size()) << method_name(m);
  }
}

void expect_same_image(const ImpostorImage& a, const ImpostorImage& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.colour, b.colour);
  EXPECT_EQ(a.normal, b.normal);
  EXPECT_EQ(a.object, b.object);
  EXPECT_EQ(a.triangle, b.triangle);
}

// The parts as every caller assembled them before there was an Impostor.
struct HandBuilt {
  ParamSet params;
  std::unique_ptr<Camera<float>> camera_f;
  std::unique_ptr<Camera<double>> camera_d;
  ImpostorImage image;
  DepthPyramid pyramid;
  std::unique_ptr<ImpostorTarget> target;

  HandBuilt(const std::string& camera, const Scene& scene, const EmbreeTracer& tracer,
            const ParamSet& overrides) {
    params = place_camera_at(camera, kEye, scene.bounding_sphere(), 96);
    for (const auto& [key, value] : overrides.values()) params.set(key, value.value, value.where);
    camera_f = make_camera<float>(camera, params);
    camera_d = make_camera<double>(camera, params);
    image = exact_capture(scene, tracer, *camera_d);
    pyramid = DepthPyramid(image);
    target = std::make_unique<ImpostorTarget>(
        ImpostorTarget{image, pyramid, *camera_f, scene.bounding_sphere()});
    set_billboard_plane(*target);
  }
};

TEST(Impostor, ExactCaptureIsTheHandBuiltOne) {
  const Scene scene = sphere_scene();
  const EmbreeTracer tracer(scene);
  for (const char* camera : {"pinhole", "spoc", "graph"}) {
    ParamSet overrides;
    if (std::string(camera) == "spoc") overrides.set("displacement", 0.4);
    const HandBuilt hand(camera, scene, tracer, overrides);
    ImpostorDescription description(camera, scene.bounding_sphere(), ImpostorPlacement::at(kEye),
                                    96, CapturePath::kExact);
    description.camera_params = overrides;
    const Impostor impostor = capture_impostor(description, scene, {.tracer = &tracer});
    SCOPED_TRACE(camera);
    ASSERT_EQ(impostor.camera_params().values().size(), hand.params.values().size());
    for (const auto& [key, value] : hand.params.values())
      EXPECT_EQ(to_text(impostor.camera_params().values().at(key).value), to_text(value.value))
          << key;
    expect_same_image(impostor.image(), hand.image);
    EXPECT_EQ(impostor.pyramid().min_max, hand.pyramid.min_max);
    const ImpostorTarget& t = impostor.target();
    EXPECT_EQ(t.bounds.center, hand.target->bounds.center);
    EXPECT_EQ(t.bounds.radius, hand.target->bounds.radius);
    EXPECT_EQ(t.billboard_normal, hand.target->billboard_normal);
    EXPECT_EQ(t.billboard_offset, hand.target->billboard_offset);
    // The same search answers, bit for bit.
    for (Method m : {Method::kCurve, Method::kHierarchical, Method::kBillboard}) {
      if (!method_supports(m, impostor.camera_f().caps())) continue;
      for (const Ray& ray : rays_at_the_front()) {
        const RayOutcome a = intersect_cpu(m, t, {}, ray),
                         b = intersect_cpu(m, *hand.target, {}, ray);
        EXPECT_EQ(a.reason, b.reason) << method_name(m);
        EXPECT_EQ(a.position, b.position) << method_name(m);
      }
    }
  }
}

TEST(Impostor, PlacedTowardADirectionAsPlaceCameraPlacesIt) {
  const BoundingSphere bounds{{0.5, -0.25, 1.0}, 2.0};
  ParamSet overrides;
  overrides.set("fov_y_deg", 30.0, SourceLocation{"view.toml", 3});
  ImpostorDescription description("pinhole", bounds,
                                  ImpostorPlacement::toward({0.3, 0.35, 1.0}, 2.5), 64);
  description.camera_params = overrides;
  const ImpostorCameras cameras = place_impostor_cameras(description);
  const ParamSet placed = place_camera("pinhole", bounds, {0.3, 0.35, 1.0}, 64, 2.5);
  for (const auto& [key, value] : placed.values()) {
    if (key == "fov_y_deg") continue;
    EXPECT_EQ(to_text(cameras.params.values().at(key).value), to_text(value.value)) << key;
  }
  // The description's values win over the placement's, and keep where they were given.
  const LocatedValue& fov = cameras.params.values().at("fov_y_deg");
  EXPECT_EQ(std::get<double>(fov.value), 30.0);
  EXPECT_EQ(fov.where.line, 3);
  EXPECT_EQ(cameras.f->width(), 64);
  EXPECT_EQ(cameras.d->height(), 64);
}

TEST(Impostor, BadInputIsAClearError) {
  const Scene scene = sphere_scene();
  const ImpostorDescription description("pinhole", scene.bounding_sphere(),
                                        ImpostorPlacement::at(kEye), 32);
  const std::string size = testing::error_of(
      [&] { Impostor(place_impostor_cameras(description), ImpostorImage(16, 32), {}); });
  EXPECT_NE(size.find("16x32"), std::string::npos) << size;
  EXPECT_NE(size.find("32x32"), std::string::npos) << size;
  const std::string raster = testing::error_of([&] { capture_impostor(description, scene, {}); });
  EXPECT_NE(raster.find("Vulkan context"), std::string::npos) << raster;
  ImpostorDescription exact = description;
  exact.capture = CapturePath::kExact;
  const std::string tracer = testing::error_of([&] { capture_impostor(exact, scene, {}); });
  EXPECT_NE(tracer.find("Embree tracer"), std::string::npos) << tracer;
  ImpostorDescription unknown = description;
  unknown.camera = "pinhol";
  unknown.camera_where = SourceLocation{"scene.toml", 7};
  const std::string name = testing::error_of([&] { place_impostor_cameras(unknown); });
  EXPECT_NE(name.find("scene.toml:7"), std::string::npos) << name;
}

class ImpostorRaster : public testing::GpuTest {};

TEST_F(ImpostorRaster, CaptureIsTheHandBuiltOne) {
  const Scene scene = sphere_scene();
  for (const char* camera : {"pinhole", "spoc"}) {
    SCOPED_TRACE(camera);
    const ParamSet params = place_camera_at(camera, kEye, scene.bounding_sphere(), 96);
    const auto camera_f = make_camera<float>(camera, params);
    RasterCapture raster(context(), camera, camera_f->width(), camera_f->height());
    raster.capture(scene, *camera_f);
    const ImpostorImage hand = raster.capture(scene, *camera_f);
    CaptureTiming timing;
    const Impostor impostor = capture_impostor(
        ImpostorDescription(camera, scene.bounding_sphere(), ImpostorPlacement::at(kEye), 96),
        scene, {.context = &context()}, &timing);
    expect_same_image(impostor.image(), hand);
    EXPECT_GT(impostor.image().size(), 0u);
    EXPECT_GE(timing.triangles_drawn, scene.triangle_count());
    EXPECT_GT(timing.submit_ms, 0.0);
  }
}

}  // namespace
}  // namespace occam
