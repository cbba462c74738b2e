// The eye's aim: the specular point of a sphere satisfies the law of reflection for every eye,
// including the eyes where the old fixed-point iteration oscillated or drifted.
#include <cmath>

#include <gtest/gtest.h>

#include "reflect/reflector_setup.h"
#include "util/error.h"

namespace occam {
namespace {

const glm::dvec3 kCentre(2.2, 0.0, 0.0), kObject(0.0);
constexpr double kRadius = 0.8;

// The iteration specular_point() used before: 20 steps of p <- c + r * normalize(e^ + o^). Kept
// here as the record of which eyes it failed: it returns its last two iterates.
std::pair<glm::dvec3, glm::dvec3> old_iteration(const glm::dvec3& eye) {
  glm::dvec3 p = kCentre - kRadius * glm::normalize(kCentre - kObject), previous = p;
  for (int i = 0; i < 20; ++i) {
    previous = p;
    p = kCentre + kRadius * glm::normalize(glm::normalize(eye - p) + glm::normalize(kObject - p));
  }
  return {previous, p};
}

// How far p is from obeying the law of reflection: the difference of the angles of incidence and
// reflection, plus how far the normal leaves the plane of the two directions (radians).
double reflection_residual(const glm::dvec3& p, const glm::dvec3& eye) {
  const glm::dvec3 n = glm::normalize(p - kCentre);
  const glm::dvec3 e = glm::normalize(eye - p), o = glm::normalize(kObject - p);
  const auto angle = [&](const glm::dvec3& d) {
    return std::atan2(glm::length(glm::cross(n, d)), glm::dot(n, d));
  };
  return std::abs(angle(e) - angle(o)) + std::abs(glm::dot(n, glm::cross(e, o)));
}

// A fixed grid of eyes around the default sphere reflector (outside it, object not straight
// behind).
std::vector<glm::dvec3> eye_grid() {
  std::vector<glm::dvec3> eyes;
  for (double x = -3.0; x <= 6.0; x += 0.25)
    for (double y = -3.0; y <= 3.0; y += 0.5)
      for (double z = -3.0; z <= 3.0; z += 0.5) {
        const glm::dvec3 e(x, y, z);
        if (glm::distance(e, kCentre) > 1.05 * kRadius && glm::length(e) > 1.05) eyes.push_back(e);
      }
  return eyes;
}

TEST(SpecularPoint, SphereSolvesTheReflectionLawWhereTheOldIterationOscillated) {
  size_t oscillating = 0, wrong = 0, checked = 0;
  for (const glm::dvec3& eye : eye_grid()) {
    const glm::dvec3 to_eye = glm::normalize(eye - kCentre), to_object = glm::normalize(-kCentre);
    if (glm::dot(to_eye, to_object) < -0.999) continue;  // straight behind: no unique point
    const glm::dvec3 p = sphere_specular_point(kCentre, kRadius, eye, kObject);
    ++checked;
    EXPECT_NEAR(glm::distance(p, kCentre), kRadius, 1e-12);
    EXPECT_LT(reflection_residual(p, eye), 1e-9) << eye.x << " " << eye.y << " " << eye.z;
    const auto [previous, last] = old_iteration(eye);
    oscillating += glm::distance(previous, last) > 1e-6;  // still moving after 20 steps
    wrong += glm::distance(last, p) > 1e-3;               // aimed elsewhere
  }
  // The grid holds eyes the old iteration failed on (824 and 684 of 6121 when this was written).
  EXPECT_GT(checked, 6000u);
  EXPECT_GT(oscillating, 500u);
  EXPECT_GT(wrong, 500u);
}

TEST(SpecularPoint, AgreesWithTheOldIterationWhereItConverged) {
  const glm::dvec3 eye(0.8, 1.5, 2.0);  // the default eye
  const auto [previous, last] = old_iteration(eye);
  ASSERT_LT(glm::distance(previous, last), 1e-9);
  EXPECT_LT(glm::distance(sphere_specular_point(kCentre, kRadius, eye, kObject), last), 1e-8);
}

TEST(SpecularPoint, ImpossibleEyesAreErrors) {
  EXPECT_THROW(sphere_specular_point(kCentre, kRadius, kCentre + glm::dvec3(0.1, 0, 0), kObject),
               Error);  // inside the sphere
  EXPECT_THROW(sphere_specular_point(kCentre, kRadius, glm::dvec3(5.0, 0, 0), kObject),
               Error);  // the object straight behind the sphere
  EXPECT_NO_THROW(sphere_specular_point(kCentre, kRadius, glm::dvec3(1.0, 0, 0), kObject));
}

TEST(SpecularPoint, PlaneIsTheMirrorImageCrossing) {
  const Reflector plane = make_reflector("plane", kCentre, kRadius);
  const glm::dvec3 eye(1.0, 0.5, 1.2);
  const glm::dvec3 p = specular_point(plane, eye, kObject);
  const glm::dvec3 n = glm::normalize(plane.normal);
  EXPECT_NEAR(glm::dot(p - plane.center, n), 0.0, 1e-12);
  EXPECT_LT(glm::length(glm::normalize(glm::normalize(eye - p) + glm::normalize(kObject - p)) - n),
            1e-9);
}

}  // namespace
}  // namespace occam
