#include "python_impostor.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>

#include <fmt/format.h>

#include "cameras/registry.h"
#include "experiment/spec/schema.h"
#include "python_answers.h"
#include "python_arrays.h"
#include "python_errors.h"
#include "util/suggest.h"

namespace occam::python {

namespace py = pybind11;

namespace {

// find_camera's Error, as a KeyProblem naming the registered cameras, unless `camera` is one.
void check_camera_name(const std::string& camera) {
  try {
    find_camera(camera, keyword_location("impostor.camera"));
  } catch (const Error& e) {
    const std::vector<std::string> names = camera_names();
    throw KeyProblem(e.what(), "impostor.camera", "one of " + join(names, ", "),
                     closest_name(camera, names));
  }
}

// A plain keyword of capture(): the camera's parameter where its table has one, an [impostor]
// key where that table has one, else a KeyProblem suggesting the closest name of either.
auto capture_place(const std::string& camera) {
  return [camera](const std::string& name) {
    const ParamTable& own = find_camera(camera, keyword_location("impostor.camera")).parameters();
    if (own.find(name)) return camera + "." + name;
    const SchemaSection& impostor = *find_section("impostor");
    if (impostor.table.find(name)) return "impostor." + name;
    std::vector<std::string> names = own.names();
    for (const std::string& key : impostor.table.names()) names.push_back(key);
    const std::string expected = fmt::format(
        "a parameter of camera '{}' or a key of [impostor]: {}", camera, join(names, ", "));
    throw KeyProblem(
        fmt::format("{}: unknown key '{}'{}; expected {}", keyword_location(name).str(), name,
                    did_you_mean(name, names), expected),
        name, expected, closest_name(name, names));
  };
}

std::shared_ptr<PythonImpostor> capture(const std::shared_ptr<PythonScene>& scene,
                                        const std::string& camera, const py::object& resolution,
                                        const py::object& path, const py::kwargs& kwargs) {
  check_camera_name(camera);
  auto impostor = std::make_shared<PythonImpostor>();
  impostor->scene = scene;
  Keys own;
  set_key(own, "impostor.camera", py::str(camera));
  if (!resolution.is_none()) set_key(own, "impostor.resolution", resolution);
  if (!path.is_none()) set_key(own, "impostor.capture", path);
  set_keywords(own, kwargs, capture_place(camera));
  impostor->keys = merged(scene->keys, own, "capture");
  impostor->point = plan_point(impostor->keys);
  check_same_stage(impostor->point.scene_key, scene->point.scene_key, "scene", "occam.Scene", own);
  impostor->context = shared_context();
  {
    const py::gil_scoped_release unlocked;
    impostor->capture = build_capture_stage(*impostor->context, *scene->stage, impostor->point);
  }
  if (impostor->capture->impostor.image().covered_count() == 0 &&
      PyErr_WarnEx(PyExc_UserWarning,
                   ("the " + camera +
                    " capture covers no texel: its camera sees none of the object (placement, "
                    "field of view, or a flat object edge-on)")
                       .c_str(),
                   1) < 0)
    throw py::error_already_set();  // warnings turned into errors
  return impostor;
}

const ImpostorImage& image_of(py::handle self) {
  return self.cast<const PythonImpostor&>().capture->impostor.image();
}

// The camera's image points and depths of (n, 3) world `points`, in its float or double twin;
// valid False (pixel and depth 0) where the camera does not project the point.
template <typename T>
py::tuple project_with(const Camera<T>& camera, const py::array_t<double>& points) {
  const auto in = points.unchecked<2>();
  const py::ssize_t n = in.shape(0);
  py::array_t<double> pixel({n, py::ssize_t(2)}), depth(n);
  py::array_t<bool> valid(n);
  auto px = pixel.mutable_unchecked<2>();
  auto d = depth.mutable_unchecked<1>();
  auto v = valid.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto p = camera.project(Vec3<T>(T(in(i, 0)), T(in(i, 1)), T(in(i, 2))));
    v(i) = p.has_value();
    px(i, 0) = p ? double(p->pixel.x) : 0.0;
    px(i, 1) = p ? double(p->pixel.y) : 0.0;
    d(i) = p ? double(p->depth) : 0.0;
  }
  return py::make_tuple(pixel, depth, valid);
}

// The world points of (n, 2) image points at depths (n,); valid False (the point 0) where the
// pair has no preimage.
template <typename T>
py::tuple unproject_with(const Camera<T>& camera, const py::array_t<double>& pixels,
                         const py::array_t<double>& depths) {
  if (depths.ndim() != 1 || depths.shape(0) != pixels.shape(0))
    throw Error("unproject: expected depths of shape (n,), one per pixel of the (n, 2) pixels");
  const auto px = pixels.unchecked<2>();
  const auto d = depths.unchecked<1>();
  const py::ssize_t n = px.shape(0);
  py::array_t<double> points({n, py::ssize_t(3)});
  py::array_t<bool> valid(n);
  auto out = points.mutable_unchecked<2>();
  auto v = valid.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto x = camera.unproject(Vec2<T>(T(px(i, 0)), T(px(i, 1))), T(d(i)));
    v(i) = x.has_value();
    for (int k = 0; k < 3; ++k) out(i, k) = x ? double((*x)[k]) : 0.0;
  }
  return py::make_tuple(points, valid);
}

void check_columns(const py::array_t<double>& a, py::ssize_t columns, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != columns)
    throw Error(std::string(what) + ": expected an (n, " + std::to_string(columns) + ") array");
}

bool in_double(const std::string& precision) {
  if (precision != "double" && precision != "float")
    throw KeyProblem("precision '" + precision + "': expected double or float", "precision",
                     "double or float", "");
  return precision == "double";
}

py::tuple project(const PythonImpostor& self, const py::array_t<double>& points,
                  const std::string& precision) {
  check_columns(points, 3, "project");
  const Impostor& i = self.capture->impostor;
  return in_double(precision) ? project_with(i.camera_d(), points)
                              : project_with(i.camera_f(), points);
}

py::tuple unproject(const PythonImpostor& self, const py::array_t<double>& pixels,
                    const py::array_t<double>& depths, const std::string& precision) {
  check_columns(pixels, 2, "unproject");
  const Impostor& i = self.capture->impostor;
  return in_double(precision) ? unproject_with(i.camera_d(), pixels, depths)
                              : unproject_with(i.camera_f(), pixels, depths);
}

// The address of one of the library's image buffers, to check that the arrays view them.
uintptr_t buffer_address(const PythonImpostor& self, const std::string& name) {
  const ImpostorImage& image = self.capture->impostor.image();
  if (name == "depth") return reinterpret_cast<uintptr_t>(image.depth.data());
  if (name == "colour") return reinterpret_cast<uintptr_t>(image.colour.data());
  if (name == "normal") return reinterpret_cast<uintptr_t>(image.normal.data());
  if (name == "object") return reinterpret_cast<uintptr_t>(image.object.data());
  if (name == "triangle") return reinterpret_cast<uintptr_t>(image.triangle.data());
  throw KeyProblem("buffer '" + name + "': expected depth, colour, normal, object or triangle",
                   "name", "depth, colour, normal, object or triangle", "");
}

}  // namespace

void bind_impostor(py::module_& m) {
  m.def("capture", &capture, py::arg("scene").none(false), py::arg("camera") = "pinhole",
        py::arg("resolution") = py::none(), py::arg("capture") = py::none(),
        "Captures the scene's object through `camera` (a registered camera) at `resolution` "
        "texels a side, rasterized on Vulkan ('raster') or traced by Embree ('exact'). Plain "
        "keywords are the camera's parameters or [impostor] keys; dotted ones are descriptor "
        "keys.");

  py::class_<PythonImpostor, std::shared_ptr<PythonImpostor>>(
      m, "Impostor",
      "A captured impostor. Its images are read-only NumPy views of the library's buffers "
      "(rows are image y).")
      .def_property_readonly(
          "camera", [](const PythonImpostor& i) { return i.point.settings.impostor.camera; })
      .def_property_readonly("keys", [](const PythonImpostor& i) { return keys_dict(i.keys); })
      .def("__repr__",
           [](const PythonImpostor& i) {
             const ImpostorImage& image = i.capture->impostor.image();
             return fmt::format("occam.Impostor(camera='{}', {}x{}, {} texels covered)",
                                i.point.settings.impostor.camera, image.width, image.height,
                                image.covered_count());
           })
      .def_property_readonly("width", [](py::object self) { return image_of(self).width; })
      .def_property_readonly("height", [](py::object self) { return image_of(self).height; })
      .def_property_readonly(
          "depth",
          [](py::object self) {
            const ImpostorImage& i = image_of(self);
            return image_view(self, i.depth.data(), i.width, i.height);
          },
          "(height, width) float32: the camera's depth, 0 where empty.")
      .def_property_readonly(
          "colour",
          [](py::object self) {
            const ImpostorImage& i = image_of(self);
            return image_view(self, &i.colour.data()->x, i.width, i.height, 4);
          },
          "(height, width, 4) float32: shaded rgb, alpha 1 where covered.")
      .def_property_readonly(
          "normal",
          [](py::object self) {
            const ImpostorImage& i = image_of(self);
            return image_view(self, &i.normal.data()->x, i.width, i.height, 4);
          },
          "(height, width, 4) float32: the unit geometric normal in xyz.")
      .def_property_readonly(
          "object",
          [](py::object self) {
            const ImpostorImage& i = image_of(self);
            return image_view(self, i.object.data(), i.width, i.height);
          },
          "(height, width) uint32: object index + 1, 0 where no surface.")
      .def_property_readonly(
          "triangle",
          [](py::object self) {
            const ImpostorImage& i = image_of(self);
            return image_view(self, i.triangle.data(), i.width, i.height);
          },
          "(height, width) uint32: the triangle of the scene's merged mesh.")
      .def_property_readonly(
          "covered_texels", [](py::object self) { return image_of(self).covered_count(); },
          "How many texels hold a surface (0: the camera sees none of the object).")
      .def_property_readonly(
          "capture_ms", [](const PythonImpostor& i) { return i.capture->timing.wall_ms; },
          "The capture's wall time in milliseconds.")
      .def("buffer_address", &buffer_address, py::arg("name"),
           "The address of the library's buffer behind an image array (depth, colour, normal, "
           "object or triangle): equal to the array's own, as it is a view.")
      .def("project", &project, py::arg("points"), py::arg("precision") = "double",
           "Image points (n, 2), depths (n,) and valid (n,) of world points (n, 3) through the "
           "impostor's camera, in its 'double' or 'float' twin.")
      .def("unproject", &unproject, py::arg("pixels"), py::arg("depths"),
           py::arg("precision") = "double",
           "World points (n, 3) and valid (n,) of image points (n, 2) at depths (n,).")
      .def("intersect", &intersect, py::arg("rays").none(false), py::arg("method") = "hierarchical",
           py::arg("device") = "vulkan",
           "Answers `rays` from the impostor with a search method on 'vulkan' or 'cpu'; plain "
           "keywords are [intersect] knobs (stride_px, max_steps, ...). Returns occam.Answers.");
}

}  // namespace occam::python
