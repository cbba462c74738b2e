#include "cameras/orthographic/orthographic.h"

#include <cmath>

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
    : TextCamera<T, device_math::OrthographicMath>(p),
      pixels_per_unit_(T(double(p.get_int("height")) / p.get_float("view_height"))) {
  using vec4 = glm::vec<4, T>;
  this->write_frame_members(math_.cam);
  math_.cam.scale = vec4(pixels_per_unit_, T(width_), T(height_), T(0));
}

template <typename T>
Vec3<T> OrthographicCamera<T>::plane_point(const Vec2<T>& pixel) const {
  const Vec2<T> xy = (pixel - Vec2<T>(T(0.5) * width_, T(0.5) * height_)) / pixels_per_unit_;
  return frame_.eye + xy.x * frame_.right + xy.y * frame_.down;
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
std::optional<glm::dmat4> OrthographicCamera<T>::world_to_ndc() const {
  const double w = width_, h = height_, n = near_, f = far_, k = pixels_per_unit_;
  // View space to NDC: project()'s pixel over the image size, w 1, z 0 at near and 1 at far.
  const glm::dmat4 to_ndc =
      this->from_rows(glm::dvec4(k / w, 0, 0, 0.5), glm::dvec4(0, k / h, 0, 0.5),
                      glm::dvec4(0, 0, 1 / (f - n), -n / (f - n)), glm::dvec4(0, 0, 0, 1));
  return to_ndc * this->world_to_view();
}

template class OrthographicCamera<float>;
template class OrthographicCamera<double>;

}  // namespace occam
