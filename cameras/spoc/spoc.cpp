#include "cameras/spoc/spoc.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace occam {

template <typename T>
const ParamTable& SpocCamera<T>::parameters() {
  static const ParamTable table = [] {
    std::vector<ParamSpec> specs = PinholeCamera<double>::reference_specs();
    specs.push_back(
        {"pole", ParamType::kVec3, glm::dvec3(0, 0, 0), "the pole: the occluder's centre (world)"});
    specs.push_back(
        {"bounding_radius", ParamType::kFloat, 1.0,
         "radius of the impostored object's bounding sphere (world): the unit of ramp depths", 0.0,
         1e12, true});
    specs.push_back({"ramp_start", ParamType::kFloat, -0.75,
                     "depth where distortion starts, in bounding radii from the pole's depth "
                     "(negative: in front)",
                     -100.0, 100.0});
    specs.push_back({"ramp_end", ParamType::kFloat, -0.25,
                     "depth of full distortion, likewise; must exceed ramp_start", -100.0, 100.0});
    specs.push_back({"displacement", ParamType::kFloat, 0.25,
                     "peak radial displacement in bounding-sphere image radii (negative: inward)",
                     -10.0, 10.0});
    specs.push_back({"falloff_radius", ParamType::kFloat, 3.0,
                     "falloff radius R in bounding-sphere image radii", 0.0, 1000.0, true});
    ParamSpec profile{
        "profile", ParamType::kString, std::string("linear"),
        "radial falloff: linear 1 - r/R (hole at the pole) or bump 4(r/R)(1 - r/R) (no hole)"};
    profile.choices = {"linear", "bump"};
    specs.push_back(profile);
    specs.push_back({"widen_fov", ParamType::kBool, true,
                     "widen the field of view so outward-displaced samples of the bounding sphere "
                     "stay in the image"});
    return ParamTable(std::move(specs));
  }();
  return table;
}

template <typename T>
std::vector<NamedParams> SpocCamera<T>::contract_parameter_sets() {
  ParamSet bump(SourceLocation{"spoc contract set 'bump'"});  // the quickstart's SPOC
  bump.set("profile", std::string("bump"));
  bump.set("displacement", 0.5);
  bump.set("falloff_radius", 3.0);
  // The ramp nearly full from the eye on, so pixels around the pole are holes at every depth.
  ParamSet hole(SourceLocation{"spoc contract set 'linear_hole'"});
  hole.set("ramp_start", -100.0);
  hole.set("ramp_end", -4.0);
  hole.set("displacement", 0.5);
  return {{"bump", bump}, {"linear_hole", hole}};
}

namespace {

// How much wider the field of view must be for the displaced silhouette of the bounding sphere
// to fit where the undisplaced one did: 1 + D f(r_b), in units of r_b (so independent of scale).
double fov_widening(const ResolvedParams& p) {
  if (!p.get_bool("widen_fov")) return 1.0;
  const double d = p.get_float("displacement"), x = 1.0 / p.get_float("falloff_radius");
  const double f = x >= 1.0                            ? 0.0
                   : p.get_string("profile") == "bump" ? 4.0 * x * (1.0 - x)
                                                       : 1.0 - x;
  return 1.0 + std::max(0.0, d * f);
}

}  // namespace

template <typename T>
SpocCamera<T>::SpocCamera(const ResolvedParams& p)
    : TextCamera<T, device_math::SpocMath>(p),
      reference_(p, 1.0 / fov_widening(p)),
      fov_scale_(T(fov_widening(p))) {
  const glm::dvec3 pole = p.get_vec3("pole");
  const PinholeCamera<double> ref_d(p, 1.0 / fov_widening(p));
  const auto pole_image = ref_d.project(pole);
  if (!pole_image) p.fail("pole", "must lie in front of the camera, between near and far");
  const double rb_world = p.get_float("bounding_radius");
  const double z0 = pole_image->depth;
  if (z0 <= rb_world)
    p.fail("bounding_radius", "the bounding sphere around the pole must not contain the camera");
  const double rb_px = ref_d.fy() * rb_world / std::sqrt(z0 * z0 - rb_world * rb_world);
  const double d = p.get_float("displacement"), r = p.get_float("falloff_radius");
  bump_ = p.get_string("profile") == "bump";
  if (!(p.get_float("ramp_end") > p.get_float("ramp_start")))
    p.fail("ramp_end", "must be greater than ramp_start");
  // dr'/dr = 1 + D g f'(r) must stay positive (the fold-free bounds in spoc.h).
  if (bump_ && std::abs(d) >= r / 4)
    p.fail("displacement",
           "the bump profile folds the image unless |displacement| < falloff_radius / 4");
  if (!bump_ && d >= r)
    p.fail("displacement",
           "the linear profile folds the image unless displacement < falloff_radius");
  pole_ = Vec2<T>(pole_image->pixel);
  pole_depth_ = T(z0);
  ramp_start_ = T(z0 + p.get_float("ramp_start") * rb_world);
  ramp_end_ = T(z0 + p.get_float("ramp_end") * rb_world);
  displacement_ = T(d * rb_px);
  falloff_ = T(r * rb_px);
  reference_.write_pinhole_members(math_.cam);
  using vec4 = glm::vec<4, T>;
  math_.cam.pole = vec4(pole_, displacement_, falloff_);
  math_.cam.ramp = vec4(ramp_start_, ramp_end_, T(bump_ ? 1 : 0), pole_depth_);
  pole_per_depth_ = math_.ppc_per_depth(pole_);
  per_pixel_x_ = Vec3<T>(math_.cam.right_far) / math_.cam.intrinsics.x;  // ppc_per_depth's terms
  per_pixel_y_ = Vec3<T>(math_.cam.down) / math_.cam.intrinsics.y;
}

template <typename T>
T SpocCamera<T>::ramp(T z) const {
  return math_.spoc_ramp(z);
}

template <typename T>
T SpocCamera<T>::distort(T r, T z) const {
  return math_.spoc_distort(r, z);
}

template <typename T>
std::optional<T> SpocCamera<T>::undistort(T rp, T z) const {
  T r = 0;
  if (!math_.spoc_undistort(rp, z, r)) return std::nullopt;
  return r;
}

template <typename T>
PixelRay<T> SpocCamera<T>::ray(const Vec2<T>& pixel) const {
  // The linear profile's outward displacement leaves no preimage for r' < D g(z); g grows with
  // depth, so a pixel inside that radius at near is inside it at every depth.
  const T hole_radius = bump_ ? T(0) : displacement_ * ramp(this->near_);
  const T rp = glm::length(pixel - pole_);
  // One ray returned from every path, so it is built in place (PixelRay is large).
  PixelRay<T> r;  // curved: evaluate unproject(pixel, depth)
  r.depth_begin = this->near_;
  r.depth_end = this->far_;
  if (!is_finite(pixel) || rp < hole_radius) {
    r.hole = true;  // PixelRay::none
    return r;
  }
  // It bends where g does, in the ramp; nowhere where the falloff is zero (r' >= R), nor at the
  // pole the bump leaves in place.
  if (displacement_ == T(0) || rp >= falloff_ || (bump_ && rp == T(0))) {
    r.bend_begin = r.bend_end = this->near_;
  } else {
    r.bend_begin = std::clamp(ramp_start_, this->near_, this->far_);
    r.bend_end = std::clamp(ramp_end_, this->near_, this->far_);
  }
  return r;
}

template <typename T>
std::optional<CurveBound<T>> SpocCamera<T>::curve_bound(const Vec2<T>& pixel, T d0, T d1) const {
  if (!is_finite(pixel) || !(d0 <= d1) || !in_depth_range(d0) || !in_depth_range(d1))
    return std::nullopt;
  const Vec2<T> q = pixel - pole_;
  const T rp = glm::length(q);
  T r0 = 0, r1 = 0;
  // Defined at both ends, the ray is defined between: the linear hole, r' < D g(z), only grows
  // with depth, and the fold-free bump has a preimage everywhere.
  if (!math_.spoc_undistort(rp, d0, r0) || !math_.spoc_undistort(rp, d1, r1)) return std::nullopt;
  // The pole pixel keeps to the pole's ray: the bump's always, the linear profile's only where
  // nothing is displaced (unproject).
  const bool at_pole = !(rp > T(0));
  if (at_pole && !bump_ && displacement_ * ramp(d1) != T(0)) return std::nullopt;
  const Vec2<T> e = at_pole ? Vec2<T>(0) : q / rp;
  // The reference ray of radius r advances per unit of depth by a + r b: the corners of the
  // quadrilateral at depths d0, d1 and radii r0, r1.
  const Vec3<T>& a = pole_per_depth_;
  const Vec3<T> b = e.x * per_pixel_x_ + e.y * per_pixel_y_;
  const Vec3<T> eye(math_.cam.eye_near);
  const Vec3<T> a0 = a + r0 * b, a1 = a + r1 * b;
  const Vec3<T> c00 = eye + d0 * a0, c01 = eye + d0 * a1, c10 = eye + d1 * a0, c11 = eye + d1 * a1;
  CurveBound<T> bound{least(least(c00, c01), least(c10, c11)),
                      greatest(greatest(c00, c01), greatest(c10, c11)),
                      d1 * std::abs(r1 - r0) * glm::length(b)};
  // Slack for the rounding of the corners and of unproject's own points.
  const Vec3<T> size = greatest(glm::abs(bound.lo), glm::abs(bound.hi));
  const T slack = T(64) * std::numeric_limits<T>::epsilon() * std::max({size.x, size.y, size.z});
  bound.lo -= Vec3<T>(slack);
  bound.hi += Vec3<T>(slack);
  if (!is_finite(bound.lo) || !is_finite(bound.hi) || !std::isfinite(bound.deviation))
    return std::nullopt;
  return bound;
}

template class SpocCamera<float>;
template class SpocCamera<double>;

}  // namespace occam
