// The SPOC's stiff places: the pole, the hole's edge, both ends of the depth ramp, profiles close
// to folding; and a check against an independent model of the linear profile.
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "cameras/registry.h"
#include "cameras/spoc/spoc.h"

namespace occam {
namespace {

// The model's set-up: 512^2, 60 degrees, eye at the origin looking down -z, pole 10 units ahead,
// the ramp from the pole's depth to 1.5 times it, D = 40 px, R = 120 px.
ParamSet model_params(const std::string& profile = "linear") {
  ParamSet p(SourceLocation{"spoc_test"});
  p.set("position", glm::dvec3(0, 0, 0));
  p.set("look_at", glm::dvec3(0, 0, -1));
  p.set("fov_y_deg", 60.0);
  p.set("width", int64_t(512));
  p.set("height", int64_t(512));
  p.set("near", 0.1);
  p.set("far", 100.0);
  p.set("pole", glm::dvec3(0, 0, -10));
  p.set("bounding_radius", 1.0);
  const double rb =
      (256.0 / std::tan(M_PI / 6)) / std::sqrt(99.0);  // image radius of the bounding sphere
  p.set("ramp_start", 0.0);
  p.set("ramp_end", 5.0);
  p.set("displacement", (profile == "bump" ? 20.0 : 40.0) / rb);  // the bump folds from R/4 = 30 px
  p.set("falloff_radius", 120.0 / rb);
  p.set("profile", profile);
  p.set("widen_fov", false);  // the model keeps its 60 degrees
  return p;
}

template <typename T>
std::unique_ptr<SpocCamera<T>> spoc(const ParamSet& p) {
  auto cam = make_camera<T>("spoc", p);
  return std::unique_ptr<SpocCamera<T>>(dynamic_cast<SpocCamera<T>*>(cam.release()));
}

TEST(Spoc, MatchesTheIndependentModel) {
  // The reference-image radius along the SPOC ray 60 px from the pole, by hand from the closed
  // form r = (r' - D g) / (1 - D g / R) (spoc.h) with D = 40, R = 120 and the ramp over 1..1.5
  // pole depths: [60.0, 60.0, 55.71, 48.0, 30.0, 30.0] at depths 0.5, 1, 1.1, 1.25, 1.5 and 2.25
  // pole depths.
  const auto cam = spoc<double>(model_params());
  EXPECT_NEAR(cam->displacement_px(), 40.0, 1e-9);
  EXPECT_NEAR(cam->falloff_px(), 120.0, 1e-9);
  const double expected[] = {60.0, 60.0, 55.71, 48.0, 30.0, 30.0};
  const double depths[] = {5.0, 10.0, 11.0, 12.5, 15.0, 22.5};
  const glm::dvec2 pixel = cam->pole_pixel() + glm::dvec2(60.0, 0.0);
  for (int i = 0; i < 6; ++i) {
    const auto x = cam->unproject(pixel, depths[i]);
    ASSERT_TRUE(x) << depths[i];
    const auto ppc = cam->reference().project(*x);
    ASSERT_TRUE(ppc);
    EXPECT_NEAR(glm::length(ppc->pixel - cam->pole_pixel()), expected[i], 0.005) << depths[i];
  }
  // The model's no-fold margin: min dr'/dr = 1 - D/R = 2/3.
  EXPECT_NEAR(1.0 - cam->displacement_px() / cam->falloff_px(), 2.0 / 3.0, 1e-12);
}

TEST(Spoc, ThePoleIsADomainEdgeNeverANaN) {
  for (const char* profile : {"linear", "bump"}) {
    const auto cam = spoc<double>(model_params(profile));
    const auto cam_f = spoc<float>(model_params(profile));
    const bool bump = std::string(profile) == "bump";
    for (double z : {5.0, 10.0, 12.0, 20.0}) {  // in front of, at, within and behind the ramp
      const glm::dvec3 on_axis(0, 0, -z);       // exactly on the pole's ray: r = 0
      const auto p = cam->project(on_axis);
      const bool displaced = cam->ramp(z) > 0;
      EXPECT_EQ(bool(p), bump || !displaced) << profile << " z=" << z;
      if (p) {
        EXPECT_TRUE(is_finite(p->pixel));
        EXPECT_LT(glm::length(p->pixel - cam->pole_pixel()), 1e-9);
      }
      const auto x = cam->unproject(cam->pole_pixel(), z);
      EXPECT_EQ(bool(x), bump || !displaced) << profile << " z=" << z;
      const auto speed = cam->ray_speed(on_axis, {1, 0, 0});
      if (speed) {
        EXPECT_TRUE(std::isfinite(*speed));
      }
      const auto pf = cam_f->project(glm::vec3(on_axis));
      if (pf) {
        EXPECT_TRUE(is_finite(pf->pixel));
      }
      // r -> 0: a hair off the axis stays finite and continuous for the bump.
      for (double eps : {1e-3, 1e-6, 1e-9}) {
        const auto q = cam->project({eps, 0, -z});
        if (!q) continue;
        EXPECT_TRUE(is_finite(q->pixel));
        if (bump) {
          EXPECT_LT(glm::length(q->pixel - cam->pole_pixel()), 1.0);
        }
        const auto back = cam->unproject(q->pixel, q->depth);
        ASSERT_TRUE(back);
        EXPECT_LT(glm::distance(*back, glm::dvec3(eps, 0, -z)), 1e-6 * z)
            << profile << " eps=" << eps;
      }
    }
  }
}

TEST(Spoc, TheHoleEdgeIsSharp) {
  const auto cam = spoc<double>(model_params("linear"));
  const double z = 20.0;  // behind the ramp: g = 1, the hole radius is D = 40 px
  const double hole = cam->displacement_px() * cam->ramp(z);
  ASSERT_NEAR(hole, 40.0, 1e-9);
  const glm::dvec2 dir(0.6, 0.8);
  EXPECT_FALSE(cam->unproject(cam->pole_pixel() + (hole - 1e-6) * dir, z));
  for (double eps : {1e-6, 1e-3, 1.0}) {
    const auto x = cam->unproject(cam->pole_pixel() + (hole + eps) * dir, z);
    ASSERT_TRUE(x) << eps;
    const auto p = cam->project(*x);
    ASSERT_TRUE(p);
    EXPECT_NEAR(glm::length(p->pixel - cam->pole_pixel()), hole + eps, 1e-6) << eps;
  }
}

TEST(Spoc, ProjectionIsContinuousAcrossBothEndsOfTheRamp) {
  for (const char* profile : {"linear", "bump"}) {
    const auto cam = spoc<double>(model_params(profile));
    const glm::dvec2 ppc_offset(30.0, -20.0);
    for (double z_end : {10.0, 15.0}) {  // z_s and z_e
      for (double eps : {1e-3, 1e-6}) {
        const auto a = cam->reference().unproject(cam->pole_pixel() + ppc_offset, z_end - eps);
        const auto b = cam->reference().unproject(cam->pole_pixel() + ppc_offset, z_end + eps);
        const auto pa = cam->project(*a), pb = cam->project(*b);
        ASSERT_TRUE(pa && pb);
        // The image moves by at most the ramp's slope times the depth step.
        EXPECT_LT(glm::length(pa->pixel - pb->pixel), 2 * eps * cam->displacement_px() / 5.0 + 1e-9)
            << profile;
        const auto back_a = cam->unproject(pa->pixel, pa->depth),
                   back_b = cam->unproject(pb->pixel, pb->depth);
        ASSERT_TRUE(back_a && back_b);
        EXPECT_LT(glm::distance(*back_a, *a), 1e-9 * z_end);
        EXPECT_LT(glm::distance(*back_b, *b), 1e-9 * z_end);
      }
    }
  }
}

TEST(Spoc, ProfilesCloseToFoldingAreAcceptedAndFoldingOnesRejected) {
  ParamSet p = model_params("bump");
  p.set("falloff_radius", 4.0);
  p.set("displacement", 0.999);  // just under R / 4
  const auto ok = spoc<double>(p);
  // Near the pole, dr'/dr = 1 + 4 D g / R is smallest (inward) or largest (outward); sample r.
  double previous = -1;
  for (int i = 0; i <= 1000; ++i) {
    const double r = ok->falloff_px() * i / 1000.0;
    const double rp = ok->distort(r, 20.0);
    EXPECT_GT(rp, previous) << "fold at r=" << r;
    previous = rp;
    const auto back = ok->undistort(rp, 20.0);
    ASSERT_TRUE(back);
    EXPECT_NEAR(*back, r, 1e-6 * ok->falloff_px());
  }
  p.set("displacement", 1.0);  // exactly R / 4: folds
  try {
    make_camera<double>("spoc", p);
    FAIL() << "expected a fold to be rejected";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("folds"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'displacement'"), std::string::npos) << e.what();
  }
  ParamSet lin = model_params("linear");
  lin.set("falloff_radius", 2.0);
  lin.set("displacement", 2.0);  // D = R folds the linear profile
  EXPECT_THROW(make_camera<double>("spoc", lin), Error);
  lin.set("displacement", -1.9);  // inward: no fold; the core goes through the pole instead
  const auto inward = spoc<double>(lin);
  int empty = 0;
  for (int i = 1; i <= 200; ++i) {
    const double r = inward->falloff_px() * i / 200.0;
    const auto x = inward->reference().unproject(inward->pole_pixel() + glm::dvec2(r, 0), 20.0);
    const auto q = inward->project(*x);
    if (!q) {
      ++empty;
      continue;
    }
    const auto back = inward->unproject(q->pixel, q->depth);
    ASSERT_TRUE(back);
    EXPECT_LT(glm::distance(*back, *x), 1e-9 * 20.0);
  }
  EXPECT_GT(empty, 0) << "the inward core should have no projection";
  EXPECT_LT(empty, 200);
}

TEST(Spoc, StiffSweepProducesNoNaNOrInf) {
  // Every answer at the stiff depths and radii is finite. The counts show the answers were
  // there to check: a camera whose unproject came back empty everywhere would pass the finiteness
  // checks alone.
  struct Answered {
    size_t unprojected = 0, projected = 0, speeds = 0;
  };
  std::map<std::string, Answered> d_by_profile;
  Answered f_answers;
  size_t cases = 0;
  for (const char* profile : {"linear", "bump"})
    for (double d : {-1.5, 0.5, 2.0}) {
      Answered& d_answers = d_by_profile[profile];
      ParamSet p = model_params(profile);
      p.set("displacement", std::string(profile) == "bump" ? d / 4 : d);
      const auto cam_d = make_camera<double>("spoc", p);
      const auto cam_f = make_camera<float>("spoc", p);
      for (double z :
           {0.1, 5.0, 9.999999, 10.0, 10.000001, 12.5, 14.999999, 15.0, 15.000001, 99.0, 100.0})
        for (double rp : {0.0, 1e-9, 1e-3, 0.5, 39.999, 40.0, 40.001, 119.9, 120.0, 300.0}) {
          ++cases;
          const glm::dvec2 pixel = dynamic_cast<const SpocCamera<double>&>(*cam_d).pole_pixel() +
                                   rp * glm::dvec2(0.8, 0.6);
          if (const auto x = cam_d->unproject(pixel, z)) {
            ++d_answers.unprojected;
            ASSERT_TRUE(is_finite(*x));
            if (const auto back = cam_d->project(*x)) {
              ++d_answers.projected;
              ASSERT_TRUE(is_finite(back->pixel) && std::isfinite(back->depth));
            }
            if (const auto speed = cam_d->ray_speed(*x, {0.3, -0.2, -1})) {
              ++d_answers.speeds;
              ASSERT_TRUE(std::isfinite(*speed));
            }
          }
          if (const auto xf = cam_f->unproject(glm::vec2(pixel), float(z))) {
            ++f_answers.unprojected;
            ASSERT_TRUE(is_finite(*xf));
            if (const auto back = cam_f->project(*xf)) {
              ++f_answers.projected;
              ASSERT_TRUE(is_finite(back->pixel) && std::isfinite(back->depth));
            }
            if (const auto speed = cam_f->ray_speed(*xf, {0.3f, -0.2f, -1.0f})) {
              ++f_answers.speeds;
              ASSERT_TRUE(std::isfinite(*speed));
            }
          }
        }
    }
  // A point unproject gives lies in the domain, so project and ray_speed answer there too.
  for (const Answered& a : {d_by_profile["linear"], d_by_profile["bump"], f_answers}) {
    EXPECT_EQ(a.projected, a.unprojected);
    EXPECT_EQ(a.speeds, a.unprojected);
  }
  // The bump has no hole: every pixel has a preimage at every depth. The linear profile's hole
  // around the pole leaves some cases without one, and only some.
  const size_t per_profile = cases / 2;
  EXPECT_EQ(d_by_profile["bump"].unprojected, per_profile);
  EXPECT_GT(d_by_profile["linear"].unprojected, per_profile / 2);
  EXPECT_LT(d_by_profile["linear"].unprojected, per_profile);
  EXPECT_GT(f_answers.unprojected, cases / 2);
}

}  // namespace
}  // namespace occam
