// The placement keys (cameras/camera_hooks.h): the pinhole's distance_scale moves its eye along
// the axis from the object, fov_margin widens or narrows the fitted field of view, the depth
// range follows the eye; bad values, and values that contradict a given key, are located errors.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "cameras/registry.h"
#include "impostor/placement.h"
#include "support/error_of.h"

namespace occam {
namespace {

const BoundingSphere kBounds{{0.5, -0.25, 1.0}, 2.0};
const glm::dvec3 kFrom{0.3, 0.35, 1.0};

double fov_deg(double margin, double distance) {
  return 2.0 * std::asin(margin / distance) * 180.0 / std::numbers::pi;
}

ParamSet given(const char* key, double value, int line = 7) {
  ParamSet g;
  g.set(key, value, SourceLocation{"tune.toml", line});
  return g;
}

TEST(Placement, DistanceScaleMovesTheEyeBackAndRefitsTheFieldOfView) {
  const ParamSet placed = place_camera("pinhole", kBounds, kFrom, 64, 2.5);
  const ParamSet moved =
      place_camera("pinhole", kBounds, kFrom, 64, 2.5, given("distance_scale", 4));
  const auto vec = [](const ParamSet& p, const char* key) {
    return std::get<glm::dvec3>(p.values().at(key).value);
  };
  const auto num = [](const ParamSet& p, const char* key) {
    return std::get<double>(p.values().at(key).value);
  };
  // Along the same axis, four times as far from the centre, still aimed at it.
  const glm::dvec3 axis = glm::normalize(kFrom);
  EXPECT_NEAR(glm::distance(vec(moved, "position"), kBounds.center), 10.0 * kBounds.radius, 1e-9);
  EXPECT_NEAR(glm::length(glm::cross(vec(moved, "position") - kBounds.center, axis)), 0.0, 1e-9);
  EXPECT_EQ(vec(moved, "look_at"), kBounds.center);
  EXPECT_NEAR(num(placed, "fov_y_deg"), fov_deg(ObjectView::kMargin, 2.5), 1e-9);
  EXPECT_NEAR(num(moved, "fov_y_deg"), fov_deg(ObjectView::kMargin, 10.0), 1e-9);
  EXPECT_NEAR(num(moved, "near"), (10.0 - ObjectView::kMargin) * kBounds.radius, 1e-9);
  EXPECT_NEAR(num(moved, "far"), (10.0 + ObjectView::kMargin) * kBounds.radius, 1e-9);
  // The key itself is kept, where it was given, and the camera builds.
  EXPECT_EQ(moved.values().at("distance_scale").where.line, 7);
  EXPECT_NO_THROW(make_camera<double>("pinhole", moved));
}

TEST(Placement, FovMarginSetsTheFieldOfViewNotTheDepthRange) {
  const ParamSet placed = place_camera("pinhole", kBounds, kFrom, 64, 2.5);
  const ParamSet wide = place_camera("pinhole", kBounds, kFrom, 64, 2.5, given("fov_margin", 1.5));
  EXPECT_NEAR(std::get<double>(wide.values().at("fov_y_deg").value), fov_deg(1.5, 2.5), 1e-9);
  for (const char* key : {"position", "near", "far"})
    EXPECT_EQ(to_text(wide.values().at(key).value), to_text(placed.values().at(key).value)) << key;
}

TEST(Placement, OnlyThePinholeDeclaresThePlacementKeys) {
  // The SPOC and graph copy the pinhole's lens keys, not its placement keys: given one, they
  // refuse it as any unknown key.
  EXPECT_EQ(find_camera("spoc").parameters().find("distance_scale"), nullptr);
  EXPECT_EQ(find_camera("graph").parameters().find("fov_margin"), nullptr);
  EXPECT_NE(find_camera("pinhole").parameters().find("distance_scale"), nullptr);
  const ParamSet spoc = place_camera("spoc", kBounds, kFrom, 64, 2.5);
  EXPECT_NEAR(std::get<double>(spoc.values().at("fov_y_deg").value),
              fov_deg(ObjectView::kMargin, 2.5), 1e-9);
  ParamSet moved = given("distance_scale", 2);
  const std::string unknown = testing::error_of(
      [&] { make_camera<double>("spoc", place_camera("spoc", kBounds, kFrom, 64, 2.5, moved)); });
  EXPECT_NE(unknown.find("distance_scale"), std::string::npos) << unknown;
}

TEST(Placement, BadPlacementKeysAreLocatedErrors) {
  const auto error = [](const ParamSet& g) {
    return testing::error_of([&] { place_camera("pinhole", kBounds, kFrom, 64, 2.5, g); });
  };
  // Out of range, as every key is checked.
  const std::string negative = error(given("distance_scale", -1.0, 3));
  EXPECT_NE(negative.find("tune.toml:3"), std::string::npos) << negative;
  EXPECT_NE(negative.find("distance_scale"), std::string::npos) << negative;
  // In range, but inside the bounding sphere: 2.5 * 0.4 = 1 radius from the centre.
  const std::string inside = error(given("distance_scale", 0.4, 4));
  EXPECT_NE(inside.find("tune.toml:4"), std::string::npos) << inside;
  EXPECT_NE(inside.find("inside its bounding sphere"), std::string::npos) << inside;
  // A margin as wide as the distance needs a field of view of 180 degrees.
  const std::string wide = error(given("fov_margin", 2.5, 5));
  EXPECT_NE(wide.find("tune.toml:5"), std::string::npos) << wide;
  EXPECT_NE(wide.find("180 degrees"), std::string::npos) << wide;
  // A key that fixes what the placement key would fit.
  ParamSet both = given("distance_scale", 2.0, 6);
  both.set("position", glm::dvec3(0, 0, 9), SourceLocation{"tune.toml", 8});
  const std::string fixed = error(both);
  EXPECT_NE(fixed.find("tune.toml:6"), std::string::npos) << fixed;
  EXPECT_NE(fixed.find("'position' is given too (tune.toml:8)"), std::string::npos) << fixed;
  ParamSet fov = given("fov_margin", 1.2, 6);
  fov.set("fov_y_deg", 30.0, SourceLocation{"tune.toml", 9});
  EXPECT_NE(error(fov).find("'fov_y_deg' is given too"), std::string::npos) << error(fov);
}

}  // namespace
}  // namespace occam
