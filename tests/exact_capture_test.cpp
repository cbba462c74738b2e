// Exact capture through cameras with holes: a hole pixel has no ray, so it costs no curve samples
// and stays empty.
#include <atomic>

#include <gtest/gtest.h>

#include "cameras/registry.h"
#include "capture/exact_capture.h"
#include "impostor/placement.h"
#include "scene/procedural.h"

namespace occam {
namespace {

// Delegates to a real camera and counts the unproject calls it gets at that camera's holes.
class HoleCountingCamera final : public Camera<double> {
 public:
  explicit HoleCountingCamera(const Camera<double>& inner) : inner_(inner) {}

  std::string_view name() const override { return inner_.name(); }
  CameraCaps caps() const override { return inner_.caps(); }
  int width() const override { return inner_.width(); }
  int height() const override { return inner_.height(); }
  double near_depth() const override { return inner_.near_depth(); }
  double far_depth() const override { return inner_.far_depth(); }
  std::optional<ImagePoint<double>> project(const glm::dvec3& world) const override {
    return inner_.project(world);
  }
  std::optional<glm::dvec3> unproject(const glm::dvec2& pixel, double depth) const override {
    ++calls;
    if (inner_.ray(pixel).hole) ++hole_calls;
    return inner_.unproject(pixel, depth);
  }
  PixelRay<double> ray(const glm::dvec2& pixel) const override { return inner_.ray(pixel); }
  std::optional<double> ray_speed(const glm::dvec3& world,
                                  const glm::dvec3& direction) const override {
    return inner_.ray_speed(world, direction);
  }
  std::vector<std::byte> pack_std140() const override { return inner_.pack_std140(); }

  mutable std::atomic<size_t> calls{0}, hole_calls{0};

 private:
  const Camera<double>& inner_;
};

TEST(ExactCapture, HolesCostNoCurveSamplesAndStayEmpty) {
  // A linear SPOC whose ramp is nearly full at near: pixels around the pole have no preimage at
  // any depth, in front of a sphere that would otherwise fill them.
  Scene scene;
  scene.objects.push_back({"sphere", make_sphere(1.0, 24, 12)});
  ParamSet params = place_camera("spoc", scene.bounding_sphere(), {0.3, 0.35, 1.0}, 64);
  params.set("ramp_start", -100.0);
  params.set("ramp_end", -1.0);
  params.set("displacement", 0.5);
  const auto spoc = make_camera<double>("spoc", params);
  const HoleCountingCamera camera(*spoc);
  const EmbreeTracer tracer(scene);
  const ImpostorImage image = exact_capture(scene, tracer, camera);

  size_t holes = 0, hole_covered = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (spoc->ray({x + 0.5, y + 0.5}).hole) {
        ++holes;
        hole_covered += image.covered(size_t(y) * image.width + x);
      }
  EXPECT_GT(holes, 100u) << "the pole should be surrounded by holes";
  EXPECT_EQ(camera.hole_calls.load(), 0u) << "hole pixels were sampled";
  EXPECT_EQ(hole_covered, 0u);
  EXPECT_GT(camera.calls.load(), 0u) << "the other pixels' curves should be sampled";
  EXPECT_GT(image.covered_count(), holes) << "the sphere should fill the rest";
}

}  // namespace
}  // namespace occam
