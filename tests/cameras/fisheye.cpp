#include "cameras/fisheye.h"

#include <cmath>
#include <numbers>

#include "cameras/std140.h"
#include "shaders/cameras/fisheye_block.h"

namespace occam {

template <typename T>
const ParamTable& FisheyeCamera<T>::parameters() {
  static const ParamTable table = [] {
    std::vector<ParamSpec> specs = view_frame_specs();
    specs.push_back({.name = "fov_deg",
                     .type = ParamType::kFloat,
                     .default_value = 180.0,
                     .doc = "field of view across the image circle, whose diameter is the height",
                     .min = 0.0,
                     .max = 180.0,
                     .min_open = true});
    for (ParamSpec& s : image_specs(0.01, 0.0, true)) specs.push_back(std::move(s));
    return ParamTable(std::move(specs));
  }();
  return table;
}

template <typename T>
void FisheyeCamera<T>::fit_to_object(const ObjectView& view, ParamSet& params) {
  params.set("fov_deg", 2.0 * view.half_angle() * 180.0 / std::numbers::pi);
}

template <typename T>
FisheyeCamera<T>::FisheyeCamera(const ResolvedParams& p) : FrameCamera<T>(p) {
  const double half = 0.5 * p.get_float("fov_deg") * std::numbers::pi / 180.0;
  max_angle_ = T(half);
  focal_ = T(0.5 * height_ / half);
  centre_ = Vec2<T>(T(0.5 * width_), T(0.5 * height_));
}

template <typename T>
std::optional<ImagePoint<T>> FisheyeCamera<T>::project(const Vec3<T>& world) const {
  const Vec3<T> v = frame_.to_view(world);
  const T distance = glm::length(v);
  if (!in_depth_range(distance)) return std::nullopt;  // also rejects NaN
  const T rho = std::hypot(v.x, v.y);
  const T angle = std::atan2(rho, v.z);
  if (!(angle <= max_angle_)) return std::nullopt;
  // angle / rho tends to 1 / z on the axis.
  const T scale = rho > T(0) ? focal_ * angle / rho : focal_ / v.z;
  const ImagePoint<T> ip{centre_ + scale * Vec2<T>(v.x, v.y), distance};
  if (!is_finite(ip.pixel)) return std::nullopt;
  return ip;
}

template <typename T>
std::optional<Vec3<T>> FisheyeCamera<T>::direction(const Vec2<T>& pixel) const {
  if (!is_finite(pixel)) return std::nullopt;
  const Vec2<T> q = pixel - centre_;
  const T r = glm::length(q);
  const T angle = r / focal_;
  if (!(angle <= max_angle_)) return std::nullopt;
  const Vec2<T> side = r > T(0) ? q * (std::sin(angle) / r) : Vec2<T>(0);
  return frame_.direction_to_world({side.x, side.y, std::cos(angle)});
}

template <typename T>
std::optional<Vec3<T>> FisheyeCamera<T>::unproject(const Vec2<T>& pixel, T depth) const {
  const auto d = direction(pixel);
  if (!d || !in_depth_range(depth)) return std::nullopt;
  const Vec3<T> p = frame_.eye + depth * *d;
  if (!is_finite(p)) return std::nullopt;
  return p;
}

template <typename T>
PixelRay<T> FisheyeCamera<T>::ray(const Vec2<T>& pixel) const {
  const auto d = direction(pixel);
  if (!d) return PixelRay<T>::none(near_, far_);  // outside the image circle
  PixelRay<T> r;
  r.depth_begin = near_;
  r.depth_end = far_;
  r.segments[0] = {frame_.eye, *d, near_, far_};
  r.segment_count = 1;
  return r;
}

template <typename T>
std::optional<T> FisheyeCamera<T>::ray_speed(const Vec3<T>& world, const Vec3<T>& direction) const {
  const T len = glm::length(direction);
  if (!project(world) || !(len > T(0)) || !std::isfinite(len)) return std::nullopt;
  const Vec3<T> v = frame_.to_view(world);
  const Vec3<T> d = frame_.direction_to_view(direction / len);
  const T rho = std::hypot(v.x, v.y);
  Vec2<T> velocity;
  if (rho > T(0)) {
    // pixel = c + f angle e, e = (x, y) / rho: differentiate angle = atan2(rho, z) and e.
    const Vec2<T> e = Vec2<T>(v.x, v.y) / rho;
    const T drho = glm::dot(e, Vec2<T>(d.x, d.y));
    const T dangle = (v.z * drho - rho * d.z) / (rho * rho + v.z * v.z);
    const T angle = std::atan2(rho, v.z);
    velocity = focal_ * (dangle * e + angle * (Vec2<T>(d.x, d.y) - e * drho) / rho);
  } else {
    velocity = focal_ * Vec2<T>(d.x, d.y) / v.z;  // on the axis the map is the pinhole's
  }
  const T speed = glm::length(velocity);
  if (!std::isfinite(speed)) return std::nullopt;
  return speed;
}

template <typename T>
std::vector<std::byte> FisheyeCamera<T>::pack_std140() const {
  device::FisheyeBlock block{};
  block.eye_near = block_vec3_w(frame_.eye, near_);
  block.right_far = block_vec3_w(frame_.right, far_);
  block.down = block_vec3_w(frame_.down, 0.0);
  block.forward = block_vec3_w(frame_.forward, 0.0);
  block.lens = block_vec4(focal_, max_angle_, centre_.x, centre_.y);
  block.image = block_vec4(width_, height_);
  return block_bytes(block);
}

template class FisheyeCamera<float>;
template class FisheyeCamera<double>;

}  // namespace occam
