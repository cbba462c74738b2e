#include "cameras/orthographic/orthographic.h"

#include <cmath>

#include "cameras/std140.h"

namespace occam {

template <typename T>
const ParamTable& OrthographicCamera<T>::parameters() {
  static const ParamTable table = [] {
    std::vector<ParamSpec> specs = view_frame_specs();
    specs.push_back({"view_height", ParamType::kFloat, 2.0, "world extent of the image height", 0.0,
                     1e12, true});
    for (ParamSpec& s : image_specs(0.0, 0.0, false)) specs.push_back(std::move(s));
    return ParamTable(std::move(specs));
  }();
  return table;
}

template <typename T>
OrthographicCamera<T>::OrthographicCamera(const ResolvedParams& p)
    : FrameCamera<T>(p),
      pixels_per_unit_(T(double(p.get_int("height")) / p.get_float("view_height"))) {}

template <typename T>
std::optional<ImagePoint<T>> OrthographicCamera<T>::project(const Vec3<T>& world) const {
  const Vec3<T> v = frame_.to_view(world);
  if (!in_depth_range(v.z)) return std::nullopt;
  const ImagePoint<T> ip{
      {v.x * pixels_per_unit_ + T(0.5) * width_, v.y * pixels_per_unit_ + T(0.5) * height_}, v.z};
  if (!is_finite(ip.pixel)) return std::nullopt;
  return ip;
}

template <typename T>
Vec3<T> OrthographicCamera<T>::plane_point(const Vec2<T>& pixel) const {
  const Vec2<T> xy = (pixel - Vec2<T>(T(0.5) * width_, T(0.5) * height_)) / pixels_per_unit_;
  return frame_.eye + xy.x * frame_.right + xy.y * frame_.down;
}

template <typename T>
std::optional<Vec3<T>> OrthographicCamera<T>::unproject(const Vec2<T>& pixel, T depth) const {
  if (!in_depth_range(depth) || !is_finite(pixel)) return std::nullopt;
  const Vec3<T> p = plane_point(pixel) + depth * frame_.forward;
  if (!is_finite(p)) return std::nullopt;
  return p;
}

template <typename T>
PixelRay<T> OrthographicCamera<T>::ray(const Vec2<T>& pixel) const {
  PixelRay<T> r;
  r.depth_begin = near_;
  r.depth_end = far_;
  if (!is_finite(pixel)) return PixelRay<T>::none(near_, far_);
  r.segments[0] = {plane_point(pixel), frame_.forward, near_, far_};
  r.segment_count = 1;
  return r;
}

template <typename T>
std::optional<T> OrthographicCamera<T>::ray_speed(const Vec3<T>& world,
                                                  const Vec3<T>& direction) const {
  const T z = frame_.to_view(world).z;
  const T len = glm::length(direction);
  if (!in_depth_range(z) || !(len > T(0)) || !std::isfinite(len)) return std::nullopt;
  const Vec3<T> d = frame_.direction_to_view(direction / len);
  return pixels_per_unit_ * std::sqrt(d.x * d.x + d.y * d.y);
}

template <typename T>
std::vector<std::byte> OrthographicCamera<T>::pack_std140() const {
  device::OrthographicBlock block{};
  block.eye_near = block_vec3_w(frame_.eye, near_);
  block.right_far = block_vec3_w(frame_.right, far_);
  block.down = block_vec3_w(frame_.down, 0.0);
  block.forward = block_vec3_w(frame_.forward, 0.0);
  block.scale = block_vec4(pixels_per_unit_, width_, height_);
  return block_bytes(block);
}

template class OrthographicCamera<float>;
template class OrthographicCamera<double>;

}  // namespace occam
