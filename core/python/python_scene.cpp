#include "python_scene.h"

#include <atomic>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "python_arrays.h"
#include "python_errors.h"
#include "util/suggest.h"
#include "vk/context.h"

namespace occam::python {

namespace py = pybind11;

namespace {

// The validation messages of contexts already gone.
std::atomic<size_t> messages_of_closed_contexts{0};
std::weak_ptr<vk::Context> shared;

}  // namespace

std::shared_ptr<vk::Context> shared_context() {
  std::shared_ptr<vk::Context> context = shared.lock();
  if (!context) {
    context.reset(new vk::Context(), [](vk::Context* closing) {
      messages_of_closed_contexts += closing->message_count();
      delete closing;
    });
    shared = context;
  }
  return context;
}

size_t vulkan_messages() {
  const std::shared_ptr<vk::Context> open = shared.lock();
  return messages_of_closed_contexts + (open ? open->message_count() : 0);
}

void check_same_stage(const std::string& planned, const std::string& owned,
                      const std::string& stage, const std::string& owner, const Keys& given) {
  if (planned == owned) return;
  std::vector<std::string> keys;
  for (const auto& [key, value] : given) keys.push_back(key);
  const std::string expected = "these keys given to " + owner;
  throw KeyProblem(fmt::format("{}: changes the {} that {} was made with; give {} to {}",
                               keywords_location(keys), stage, owner, join(keys, ", "), owner),
                   keys.empty() ? "" : keys.front(), expected, "");
}

namespace {

std::string in_scene(const std::string& name) {
  return "scene." + name;
}

std::shared_ptr<PythonScene> make_scene(const py::object& object, const py::object& reflector,
                                        const py::object& eye, const py::kwargs& kwargs) {
  auto scene = std::make_shared<PythonScene>();
  if (!object.is_none()) set_key(scene->keys, "scene.object", object);
  if (!reflector.is_none()) set_key(scene->keys, "scene.reflector", reflector);
  if (!eye.is_none()) set_key(scene->keys, "scene.eye", eye);
  set_keywords(scene->keys, kwargs, in_scene);
  scene->point = plan_point(scene->keys);
  const py::gil_scoped_release unlocked;
  scene->stage = build_scene_stage(scene->point);
  return scene;
}

std::shared_ptr<PythonRays> make_rays(const std::shared_ptr<PythonScene>& scene,
                                      const py::object& kind, const py::kwargs& kwargs) {
  auto rays = std::make_shared<PythonRays>();
  rays->scene = scene;
  Keys own;
  if (!kind.is_none()) {
    set_key(own, "scene.rays", kind);
    const std::string made_for = scene->point.text("scene.rays");
    if (std::get<std::string>(own.at("scene.rays")) != made_for)
      throw KeyProblem(fmt::format("kind '{}': the scene was made for {}ed rays, and the glass "
                                   "or mirror is part of the scene; make it with "
                                   "occam.Scene(..., rays='{}')",
                                   py::str(kind).cast<std::string>(), made_for,
                                   py::str(kind).cast<std::string>()),
                       "scene.rays", made_for, "");
  }
  set_keywords(own, kwargs, in_scene);
  rays->keys = merged(scene->keys, own, "Scene.rays");
  rays->point = plan_point(rays->keys);
  check_same_stage(rays->point.scene_key, scene->point.scene_key, "scene", "occam.Scene", own);
  const std::shared_ptr<vk::Context> context = shared_context();
  const py::gil_scoped_release unlocked;
  rays->truth =
      build_truth_stage(*scene->stage, rays->point, rays->point.frames[0].eye, context.get());
  return rays;
}

// Embree's hits of `rays` on the scene's object: t and position 0 where there is none.
py::dict trace(const std::shared_ptr<PythonScene>& self, const PythonRays& rays) {
  if (rays.scene != self) throw Error("trace: the rays are of another occam.Scene");
  const PythonScene& scene = *self;
  const std::vector<Ray>& r = rays.truth->rays.rays;
  std::vector<Hit> hits(r.size());
  {
    const py::gil_scoped_release unlocked;
    scene.stage->tracer->trace(r, hits);
  }
  const auto n = py::ssize_t(r.size());
  py::array_t<bool> hit(n);
  py::array_t<double> t(n), position({n, py::ssize_t(3)}), normal({n, py::ssize_t(3)});
  py::array_t<int64_t> object(n), triangle(n);
  auto h = hit.mutable_unchecked<1>();
  auto tt = t.mutable_unchecked<1>();
  auto p = position.mutable_unchecked<2>(), nn = normal.mutable_unchecked<2>();
  auto o = object.mutable_unchecked<1>(), tri = triangle.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Hit& x = hits[size_t(i)];
    h(i) = x.hit();
    tt(i) = x.hit() ? x.t : 0.0;
    const glm::dvec3 at =
        x.hit() ? r[size_t(i)].origin + x.t * r[size_t(i)].direction : glm::dvec3(0.0);
    for (int k = 0; k < 3; ++k) {
      p(i, k) = at[k];
      nn(i, k) = x.hit() ? double(x.normal[k]) : 0.0;
    }
    o(i) = x.hit() ? int64_t(x.object) : -1;
    tri(i) = x.hit() ? int64_t(x.triangle) : -1;
  }
  py::dict out;
  out["hit"] = hit;
  out["t"] = t;
  out["position"] = position;
  out["normal"] = normal;
  out["object"] = object;
  out["triangle"] = triangle;
  return out;
}

void bind_scene_class(py::module_& m) {
  py::class_<PythonScene, std::shared_ptr<PythonScene>>(
      m, "Scene",
      "A scene as an experiment descriptor gives it: the object, the reflector and the eye, with "
      "any other descriptor key (a plain name is a [scene] key, a dotted one is the key as a "
      "descriptor spells it: **{'shape.radius': 0.5}). The keys are checked as a descriptor's are; "
      "a bad one raises occam.Error.")
      .def(py::init(&make_scene), py::arg("object") = py::none(), py::arg("reflector") = py::none(),
           py::arg("eye") = py::none())
      .def_property_readonly(
          "keys", [](const PythonScene& s) { return keys_dict(s.keys); },
          "The keys given, checked and coerced.")
      .def("__repr__",
           [](const PythonScene& s) {
             return fmt::format("occam.Scene(object={}, rays={}, eye_resolution={})",
                                to_string(s.point.at("scene.object")),
                                to_string(s.point.at("scene.rays")),
                                s.point.settings.scene.eye_resolution);
           })
      .def_property_readonly(
          "warnings", [](const PythonScene& s) { return s.point.warnings; },
          "What planning warned of (an eye that sees nothing of the object, a mesh rounded).")
      .def_property_readonly(
          "bounds",
          [](const PythonScene& s) {
            const BoundingSphere& b = s.stage->bounds;
            return py::make_tuple(py::make_tuple(b.center.x, b.center.y, b.center.z), b.radius);
          },
          "The object's bounding sphere: (centre, radius).")
      .def("rays", &make_rays, py::arg("kind") = py::none(),
           "The eye's secondary rays off the reflector, of the kind the scene was made for "
           "(scene.rays: 'reflect', or 'refract' through solid glass); keywords are [scene] keys "
           "that do not change the scene.")
      .def("trace", &trace, py::arg("rays").none(false),
           "The exact hits of `rays` on the object, traced by Embree: a dict of arrays hit, t, "
           "position, normal, object and triangle (t, position and normal 0, object and "
           "triangle -1 where hit is False).");
}

void bind_rays(py::module_& m) {
  py::class_<PythonRays, std::shared_ptr<PythonRays>>(
      m, "Rays", "The secondary rays of a scene's eye, one per eye pixel that sees the reflector.")
      .def("__len__", [](const PythonRays& r) { return r.truth->rays.rays.size(); })
      .def("__repr__",
           [](const PythonRays& r) {
             return fmt::format("occam.Rays({} {}ed rays of a {}x{} eye)",
                                r.truth->rays.rays.size(), r.point.text("scene.rays"),
                                r.truth->rays.width, r.truth->rays.height);
           })
      .def_property_readonly("kind", [](const PythonRays& r) { return r.point.text("scene.rays"); })
      .def_property_readonly("keys", [](const PythonRays& r) { return keys_dict(r.keys); })
      .def_property_readonly("width", [](const PythonRays& r) { return r.truth->rays.width; })
      .def_property_readonly("height", [](const PythonRays& r) { return r.truth->rays.height; })
      .def_property_readonly(
          "origins",
          [](py::object self) {
            const auto& r = self.cast<const PythonRays&>().truth->rays.rays;
            return record_view(self, r.empty() ? nullptr : &r[0].origin.x, r.size(), sizeof(Ray),
                               {3});
          },
          "(n, 3) float64, a view of the library's rays.")
      .def_property_readonly(
          "directions",
          [](py::object self) {
            const auto& r = self.cast<const PythonRays&>().truth->rays.rays;
            return record_view(self, r.empty() ? nullptr : &r[0].direction.x, r.size(), sizeof(Ray),
                               {3});
          },
          "(n, 3) float64 unit directions, a view of the library's rays.")
      .def_property_readonly(
          "pixels",
          [](py::object self) {
            const auto& p = self.cast<const PythonRays&>().truth->rays.pixel;
            return record_view(self, p.data(), p.size(), sizeof(uint32_t));
          },
          "(n,) uint32: each ray's eye pixel, row-major in a width x height image.")
      .def_property_readonly(
          "surface_points",
          [](py::object self) {
            const auto& p = self.cast<const PythonRays&>().truth->rays.surface_point;
            return record_view(self, p.empty() ? nullptr : &p[0].x, p.size(), sizeof(glm::vec3),
                               {3});
          },
          "(n, 3) float32: where each ray leaves the reflector.")
      .def_property_readonly(
          "surface_normals",
          [](py::object self) {
            const auto& p = self.cast<const PythonRays&>().truth->rays.surface_normal;
            return record_view(self, p.empty() ? nullptr : &p[0].x, p.size(), sizeof(glm::vec3),
                               {3});
          },
          "(n, 3) float32: the reflector's normal there.");
}

}  // namespace

void bind_scene(py::module_& m) {
  bind_scene_class(m);
  bind_rays(m);
}

}  // namespace occam::python
