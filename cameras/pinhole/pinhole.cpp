#include "cameras/pinhole/pinhole.h"

#include <cmath>
#include <numbers>

namespace occam {

template <typename T>
std::vector<ParamSpec> PinholeCamera<T>::reference_specs() {
  std::vector<ParamSpec> specs = view_frame_specs();
  specs.push_back({"fov_y_deg", ParamType::kFloat, 45.0,
                   "vertical field of view in degrees (unless fx is set)", 0.0, 180.0, true, true});
  specs.push_back({"fx", ParamType::kFloat, 0.0,
                   "focal length in pixels along x; 0 derives fx = fy from fov_y_deg", 0.0, 1e12});
  specs.push_back(
      {"fy", ParamType::kFloat, 0.0, "focal length in pixels along y; 0 takes fx", 0.0, 1e12});
  specs.push_back({"cx", ParamType::kFloat, -1.0,
                   "principal point x in pixels; negative: image centre", -1.0, 1e9});
  specs.push_back({"cy", ParamType::kFloat, -1.0,
                   "principal point y in pixels; negative: image centre", -1.0, 1e9});
  for (ParamSpec& s : image_specs(0.01, 0.0, true)) specs.push_back(std::move(s));
  return specs;
}

template <typename T>
const ParamTable& PinholeCamera<T>::parameters() {
  static const ParamTable table = [] {
    std::vector<ParamSpec> specs = reference_specs();
    for (ParamSpec& s : placement_specs()) specs.push_back(std::move(s));
    return ParamTable(std::move(specs));
  }();
  return table;
}

template <typename T>
void PinholeCamera<T>::fit_to_object(const ObjectView& view, ParamSet& params) {
  params.set("fov_y_deg", 2.0 * view.half_angle() * 180.0 / std::numbers::pi);
}

template <typename T>
PinholeCamera<T>::PinholeCamera(const ResolvedParams& p, double focal_scale)
    : TextCamera<T, device_math::PinholeCameraMath>(p) {
  double fy = p.get_float("fy"), fx = p.get_float("fx");
  if (fx == 0.0) {
    fy = 0.5 * height_ / std::tan(0.5 * p.get_float("fov_y_deg") * std::numbers::pi / 180.0);
    fx = fy;
  } else if (fy == 0.0) {
    fy = fx;
  }
  // Cameras built on a reference pinhole may widen its field of view.
  fx *= focal_scale;
  fy *= focal_scale;
  fx_ = T(fx);
  fy_ = T(fy);
  cx_ = T(p.get_float("cx") < 0.0 ? 0.5 * width_ : p.get_float("cx"));
  cy_ = T(p.get_float("cy") < 0.0 ? 0.5 * height_ : p.get_float("cy"));
  using vec4 = glm::vec<4, T>;
  this->write_frame_members(math_.cam);
  math_.cam.intrinsics = vec4(fx_, fy_, cx_, cy_);
  math_.cam.image = vec4(T(width_), T(height_), T(0), T(0));
}

template <typename T>
PixelRay<T> PinholeCamera<T>::ray(const Vec2<T>& pixel) const {
  PixelRay<T> r;
  r.depth_begin = near_;
  r.depth_end = far_;
  if (!is_finite(pixel)) return PixelRay<T>::none(near_, far_);
  const Vec3<T> d = math_.ppc_per_depth(pixel);
  if (!is_finite(d)) return PixelRay<T>::none(near_, far_);
  r.segments[0] = {frame_.eye, d, near_, far_};
  r.segment_count = 1;
  return r;
}

template <typename T>
std::optional<glm::dmat4> PinholeCamera<T>::world_to_ndc() const {
  const double w = width_, h = height_, n = near_, f = far_;
  // View space to NDC: project()'s pixel over the image size, w the depth, z 0 at near, 1 at far.
  const glm::dmat4 to_ndc =
      this->from_rows(glm::dvec4(double(fx_) / w, 0, double(cx_) / w, 0),
                      glm::dvec4(0, double(fy_) / h, double(cy_) / h, 0),
                      glm::dvec4(0, 0, f / (f - n), -f * n / (f - n)), glm::dvec4(0, 0, 1, 0));
  return to_ndc * this->world_to_view();
}

template class PinholeCamera<float>;
template class PinholeCamera<double>;

}  // namespace occam
