#include "cameras/spoc/spoc.h"

#include <algorithm>
#include <cmath>

namespace occam {

template <typename T>
const ParamTable& SpocCamera<T>::parameters() {
  static const ParamTable table = [] {
    std::vector<ParamSpec> specs = PinholeCamera<double>::parameters().specs();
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
    : FrameCamera<T>(p), reference_(p, 1.0 / fov_widening(p)), fov_scale_(T(fov_widening(p))) {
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
}

template <typename T>
T SpocCamera<T>::ramp(T z) const {
  return std::clamp((z - ramp_start_) / (ramp_end_ - ramp_start_), T(0), T(1));
}

template <typename T>
T SpocCamera<T>::falloff(T r) const {
  const T x = r / falloff_;
  if (x >= T(1)) return T(0);
  return bump_ ? T(4) * x * (T(1) - x) : T(1) - x;
}

template <typename T>
T SpocCamera<T>::falloff_derivative(T r) const {
  const T x = r / falloff_;
  if (x >= T(1)) return T(0);
  return bump_ ? T(4) * (T(1) - T(2) * x) / falloff_ : T(-1) / falloff_;
}

template <typename T>
T SpocCamera<T>::distort(T r, T z) const {
  return r + displacement_ * ramp(z) * falloff(r);
}

template <typename T>
std::optional<T> SpocCamera<T>::undistort(T rp, T z) const {
  const T g = displacement_ * ramp(z);  // G: the displacement at this depth, pixels
  if (g == T(0) || rp >= falloff_) return rp;
  if (!bump_) {
    const T r = (rp - g) / (T(1) - g / falloff_);
    if (r < T(0)) return std::nullopt;  // the hole around the pole
    return r;
  }
  // r' = r + G 4 (r/R)(1 - r/R): a quadratic in r; take the root continuous with r = r'.
  const T b = T(1) + T(4) * g / falloff_;
  const T disc = b * b - T(16) * g * rp / (falloff_ * falloff_);
  if (disc < T(0)) return std::nullopt;
  return T(2) * rp / (b + std::sqrt(disc));
}

template <typename T>
std::optional<ImagePoint<T>> SpocCamera<T>::project(const Vec3<T>& world) const {
  const auto p = reference_.project(world);
  if (!p) return std::nullopt;
  const Vec2<T> q = p->pixel - pole_;
  const T r = glm::length(q);
  const T g = displacement_ * ramp(p->depth);
  if (!(r > T(0))) {
    // At the pole the radial direction is undefined: only an undisplaced pole has an image.
    if (g != T(0) && !bump_) return std::nullopt;
    return ImagePoint<T>{pole_, p->depth};
  }
  const T rp = distort(r, p->depth);
  if (rp < T(0)) return std::nullopt;  // inward displacement through the pole
  const ImagePoint<T> ip{pole_ + q * (rp / r), p->depth};
  if (!is_finite(ip.pixel)) return std::nullopt;
  return ip;
}

template <typename T>
std::optional<Vec3<T>> SpocCamera<T>::unproject(const Vec2<T>& pixel, T depth) const {
  if (!in_depth_range(depth) || !is_finite(pixel)) return std::nullopt;
  const Vec2<T> q = pixel - pole_;
  const T rp = glm::length(q);
  // The pole pixel itself has a preimage only where nothing is displaced radially there.
  if (rp == T(0) && displacement_ * ramp(depth) != T(0) && !bump_) return std::nullopt;
  const auto r = undistort(rp, depth);
  if (!r) return std::nullopt;
  return reference_.unproject(rp > T(0) ? pole_ + q * (*r / rp) : pole_, depth);
}

template <typename T>
PixelRay<T> SpocCamera<T>::ray(const Vec2<T>& pixel) const {
  // The linear profile's outward displacement leaves no preimage for r' < D g(z); g grows with
  // depth, so a pixel inside that radius at near is inside it at every depth.
  const T hole_radius = bump_ ? T(0) : displacement_ * ramp(this->near_);
  if (!is_finite(pixel) || glm::length(pixel - pole_) < hole_radius)
    return PixelRay<T>::none(this->near_, this->far_);
  PixelRay<T> r;  // curved: evaluate unproject(pixel, depth)
  r.depth_begin = this->near_;
  r.depth_end = this->far_;
  return r;
}

template <typename T>
std::optional<T> SpocCamera<T>::ray_speed(const Vec3<T>& world, const Vec3<T>& direction) const {
  const auto p = reference_.project(world);
  const T len = glm::length(direction);
  if (!p || !(len > T(0)) || !std::isfinite(len)) return std::nullopt;
  const Vec3<T> d = direction / len;
  const Vec3<T> v = reference_.frame().to_view(world);
  const Vec3<T> dv = reference_.frame().direction_to_view(d);
  // The reference pinhole's image velocity (quotient rule) and the depth's rate.
  const Vec2<T> dp{reference_.fx() * (dv.x * v.z - v.x * dv.z) / (v.z * v.z),
                   reference_.fy() * (dv.y * v.z - v.y * dv.z) / (v.z * v.z)};
  const T dz = dv.z;
  const T g = ramp(p->depth);
  const T dg =
      (p->depth > ramp_start_ && p->depth < ramp_end_) ? T(1) / (ramp_end_ - ramp_start_) : T(0);
  const Vec2<T> q = p->pixel - pole_;
  const T r = glm::length(q);
  Vec2<T> velocity;
  if (!(r > T(0))) {
    if (displacement_ * g != T(0) && !bump_) return std::nullopt;
    velocity =
        (T(1) + displacement_ * g * falloff_derivative(T(0))) * dp;  // the map is a scaling there
  } else {
    const Vec2<T> e = q / r;
    const T dr = glm::dot(e, dp);
    const T rp = distort(r, p->depth);
    if (rp < T(0)) return std::nullopt;
    const T drp = dr * (T(1) + displacement_ * g * falloff_derivative(r)) +
                  displacement_ * falloff(r) * dg * dz;
    velocity = drp * e + rp * (dp - e * dr) / r;
  }
  const T speed = glm::length(velocity);
  if (!std::isfinite(speed)) return std::nullopt;
  return speed;
}

template <typename T>
std::vector<std::byte> SpocCamera<T>::pack_std140() const {
  device::SpocBlock block{};
  reference_.write_pinhole_members(block);
  block.pole = block_vec4(pole_.x, pole_.y, displacement_, falloff_);
  block.ramp = block_vec4(ramp_start_, ramp_end_, bump_ ? 1.0 : 0.0, pole_depth_);
  return block_bytes(block);
}

template class SpocCamera<float>;
template class SpocCamera<double>;

}  // namespace occam
