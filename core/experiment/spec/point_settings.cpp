#include "experiment/spec/point_settings.h"

#include "scene/object_source.h"
#include "util/suggest.h"

namespace occam {
namespace {

// Each enum's spelling in descriptors (tables of static storage: choice() keeps references).
constexpr NameTable<SecondaryKind, 2> kSecondaryKinds = {
    {{SecondaryKind::kReflect, "reflect"}, {SecondaryKind::kRefract, "refract"}}};
constexpr NameTable<CapturePath, 2> kCapturePaths = {
    {{CapturePath::kRaster, "raster"}, {CapturePath::kExact, "exact"}}};
// The face maps list exact first: their default.
constexpr NameTable<CapturePath, 2> kFaceMapCaptures = {
    {{CapturePath::kExact, "exact"}, {CapturePath::kRaster, "raster"}}};
constexpr NameTable<Device, 2> kDevices = {{{Device::kVulkan, "vulkan"}, {Device::kCpu, "cpu"}}};
constexpr NameTable<Truth, 2> kTruths = {
    {{Truth::kEmbree, "embree"}, {Truth::kAnalytic, "analytic"}}};
constexpr NameTable<LengthUnit, 2> kLengthUnits = {
    {{LengthUnit::kBoundingRadii, "bounding_radii"}, {LengthUnit::kTexels, "texels"}}};
constexpr NameTable<CapturePolicy, 4> kCapturePolicies = {
    {{CapturePolicy::kOnce, "once"},
     {CapturePolicy::kEveryFrame, "every_frame"},
     {CapturePolicy::kEveryK, "every_k"},
     {CapturePolicy::kOnError, "on_error"}}};
constexpr NameTable<EyePathKind, 5> kEyePathKinds = {{{EyePathKind::kNone, "none"},
                                                      {EyePathKind::kOrbit, "orbit"},
                                                      {EyePathKind::kDolly, "dolly"},
                                                      {EyePathKind::kLine, "line"},
                                                      {EyePathKind::kList, "list"}}};
constexpr NameTable<MotionKind, 3> kMotionKinds = {
    {{MotionKind::kNone, "none"}, {MotionKind::kRigid, "rigid"}, {MotionKind::kWobble, "wobble"}}};

// The section's values from a point's "<prefix><key>" entries.
template <class S>
S read_section(const FieldTable<S>& fields, const std::map<std::string, ParamValue>& params,
               const std::string& prefix) {
  return read_fields<S>(fields, [&](const std::string& name) -> const ParamValue* {
    const auto it = params.find(prefix + name);
    return it == params.end() ? nullptr : &it->second;
  });
}

const ParamValue& knob_default(const std::string& name) {
  static const std::vector<ParamSpec> specs = intersect_knob_specs();
  for (const ParamSpec& spec : specs)
    if (spec.name == name) return spec.default_value;
  throw Error("no [intersect] knob '" + name + "'");
}

}  // namespace

std::string_view capture_policy_name(CapturePolicy policy) {
  return name_in(kCapturePolicies, policy);
}

std::string_view length_unit_name(LengthUnit unit) {
  return name_in(kLengthUnits, unit);
}

const FieldTable<ExperimentSettings>& experiment_fields() {
  using S = ExperimentSettings;
  static const FieldTable<S> fields = {
      field("name", &S::name, "results go to results/<name>/"),
      field("seed", &S::seed, "seed for anything random", between(0, 4294967295.0)),
      field("description", &S::description, "the question the experiment answers"),
  };
  return fields;
}

const FieldTable<SceneSettings>& scene_fields() {
  using S = SceneSettings;
  static const FieldTable<S> fields = {
      field("object", &S::object,
            "mesh file, assimp:<path>, or procedural:<" + join(procedural_object_names(), "|") +
                ">; a mesh is scaled to bounding radius 1 at the origin, a procedural object "
                "sized by [shape] (about the unit sphere by default)"),
      field("reflector", &S::reflector,
            "reflector shape: sphere, plane, torus, or an object as scene.object takes (a mesh "
            "file, assimp:<path>, procedural:<name>) scaled to reflector_radius about "
            "reflector_center"),
      field("reflector_center", &S::reflector_center, "reflector centre, bounding radii"),
      field("reflector_radius", &S::reflector_radius, "reflector radius (plane: half side)",
            above(0.0, 1e6)),
      field("eye", &S::eye,
            "eye position; it looks at the specular point, or for refract rays at the reflector's "
            "centre (default: one per reflector shape that sees the object in it, this one for "
            "the sphere; for refract rays one beyond the glass, reflect/reflector_setup.h)"),
      field("eye_fov_y_deg", &S::eye_fov_y_deg, "eye field of view, degrees", above(0.0, 179.0)),
      field("eye_resolution", &S::eye_resolution, "eye image width and height", between(8, 4096)),
      choice("rays", &S::rays, kSecondaryKinds, "secondary ray type"),
      field("eta", &S::eta, "relative index of refraction for refract rays", above(0.0, 10.0)),
      choice("exit", &S::exit, kAllExitMethods, exit_method_name,
             "where refract rays leave the glass: single bends them once at the entry (no exit "
             "surface); exact follows them through the solid reflector (index 1 / eta) and out; "
             "back_search searches the glass's back-face map along the refracted ray; wyman05 "
             "blends the thickness along the eye ray and along the normal (Wyman 2005); tir_k "
             "marches the front and back face maps, reflecting inside up to max_bounces times "
             "(Davis & Wyman 2007); read only with rays = \"refract\""),
      field("back_face_resolution", &S::back_face_resolution,
            "back_search, wyman05 and tir_k: the face maps' width and height, a pinhole at the "
            "eye (read only with those exits)",
            between(8, 8192)),
      field("face_map_camera", &S::face_map_camera,
            "back_search, wyman05 and tir_k: the registered camera the face maps are captured "
            "through, at the eye and fitted to the glass, with the descriptor's keys of that "
            "camera ([camera.<name>], sweeps; read only with those exits)"),
      choice("face_map_capture", &S::face_map_capture, kFaceMapCaptures,
             "how the face maps are captured: exact (Embree along each texel's ray) or raster "
             "(Vulkan, by depth peeling; the camera must declare raster capture)"),
      field("face_layer_pairs", &S::face_layer_pairs,
            "tir_k: the spans of glass along each face-map texel's ray it captures (front and "
            "back faces of each; 1 as in Davis & Wyman 2007, more for glass the eye sees through "
            "several times; read only with scene.exit = \"tir_k\")",
            between(1, 8)),
      field("max_bounces", &S::max_bounces,
            "total internal reflections an exact path through the glass may take, and those "
            "tir_k follows; one more ends it (read only with rays = \"refract\")",
            between(0, 1000)),
      field("import_memory", &S::import_memory,
            "MiB of address space the child process importing scene.object's mesh file may "
            "take, for a large mesh the default refuses (0: 64 times the file's bytes, at least "
            "1 GiB; scene/import_memory.h); it changes no number, so it is not part of a point's "
            "id",
            between(0, 16777216)),
  };
  return fields;
}

std::string_view eye_path_kind_name(EyePathKind kind) {
  return name_in(kEyePathKinds, kind);
}

const FieldTable<EyePathSettings>& eye_path_fields() {
  using S = EyePathSettings;
  static const FieldTable<S> fields = {
      choice("kind", &S::kind, kEyePathKinds,
             "how the eye moves over the point's frames; the impostor is placed for scene.eye "
             "and captured once for all of them"),
      field("frames", &S::frames, "frames of an orbit, dolly or line, first and last included",
            between(1, 1024)),
      field("from_deg", &S::from_deg, "orbit: first angle about the axis, degrees (0 is scene.eye)",
            between(-360.0, 360.0)),
      field("to_deg", &S::to_deg, "orbit: last angle about the axis, degrees",
            between(-360.0, 360.0)),
      field("axis", &S::axis,
            "orbit: the axis through the reflector centre; [0, 0, 0]: the one perpendicular to "
            "scene.eye's offset nearest to world up, so the orbit's angle is the eye angle"),
      field("from_scale", &S::from_scale,
            "dolly: first eye distance from the reflector centre, in multiples of scene.eye's",
            above(0.0, 100.0)),
      field("to_scale", &S::to_scale, "dolly: last eye distance, in the same multiples",
            above(0.0, 100.0)),
      field("end", &S::end, "line: the last eye (the first is scene.eye); required for a line"),
      field("positions", &S::positions,
            "list: the eyes, [[x, y, z], ...] (or the text \"[x, y, z], [x, y, z]\"); required "
            "for a list"),
  };
  return fields;
}

std::string_view motion_kind_name(MotionKind kind) {
  return name_in(kMotionKinds, kind);
}

const FieldTable<MotionSettings>& motion_fields() {
  using S = MotionSettings;
  static const FieldTable<S> fields = {
      choice("kind", &S::kind, kMotionKinds,
             "rigid: the object turns and moves over the point's frames; wobble: its surface "
             "ripples along its normals (time is the frame index); each frame's ground truth is "
             "traced on the moved object"),
      field("frames", &S::frames, "frames, first and last included", between(1, 1024)),
      field("translate", &S::translate,
            "the object's displacement at the last frame, bounding radii"),
      field("axis", &S::axis, "the axis through the object's centre it turns about"),
      field("rotate_deg", &S::rotate_deg, "the object's turn at the last frame, degrees",
            between(-3600.0, 3600.0)),
      field("amplitude", &S::amplitude,
            "wobble: the ripple's amplitude along the normals, bounding radii", between(0.0, 1.0)),
      field("wavenumber", &S::wavenumber,
            "wobble: the ripple's wavenumber along y, radians per bounding radius",
            between(0.0, 1000.0)),
      field("rate", &S::rate, "wobble: the ripple's phase step, radians per frame",
            between(-100.0, 100.0)),
  };
  return fields;
}

const FieldTable<ImpostorSettings>& impostor_fields() {
  using S = ImpostorSettings;
  static const FieldTable<S> fields = {
      field("camera", &S::camera, "camera model (see occam cameras)"),
      field("resolution", &S::resolution, "impostor width and height", between(8, 8192)),
      choice("capture", &S::capture, kCapturePaths, "raster on Vulkan, or exact through Embree"),
      choice("capture_policy", &S::capture_policy, kCapturePolicies,
             "when a point with several frames captures again: at its first frame only, at "
             "every frame, every capture_every_k frames, or when the object has moved more "
             "than capture_on_error_texels in the impostor since its last capture"),
      field("capture_every_k", &S::capture_every_k,
            "capture_policy = \"every_k\": frames between captures", between(1, 1024)),
      field("capture_on_error_texels", &S::capture_on_error_texels,
            "capture_policy = \"on_error\": the object's largest motion in the impostor image "
            "since the last capture, texels, past which a frame captures again",
            between(0.0, 1e6)),
  };
  return fields;
}

namespace {

// [intersect]'s keys besides the knobs, whose table is intersect/intersect_params.h's.
const FieldTable<IntersectSettings>& intersect_selection_fields() {
  using S = IntersectSettings;
  static const FieldTable<S> fields = {
      choice("method", &S::method, kAllMethods, method_name, "intersection method"),
      choice("device", &S::device, kDevices, "where the method runs"),
  };
  return fields;
}

constexpr NameTable<ProbeProxy, 2> kProbeProxies = {
    {{ProbeProxy::kSphere, "sphere"}, {ProbeProxy::kBox, "box"}}};

// [intersect]'s keys of the cube-map methods besides envmap, each read by the methods named in
// its doc (cube_probe_key_applies).
const FieldTable<CubeProbeSettings>& cube_probe_fields() {
  using S = CubeProbeSettings;
  static const FieldTable<S> fields = {
      field("probe_offset", &S::probe_offset,
            "parallax_cube and distance_impostor: the cube map's centre from the reflector's "
            "centre, bounding radii ([0, 0, 0]: the reflector's centre, envmap's cube map)"),
      choice("proxy", &S::proxy, kProbeProxies,
             "parallax_cube: the proxy the lookup direction is corrected through, the object's "
             "bounding sphere or axis-aligned bounding box"),
      field("proxy_scale", &S::proxy_scale,
            "parallax_cube: the proxy's size over the object's bounds, about their centre",
            above(0.0, 1e3)),
      field("iterations", &S::iterations,
            "distance_impostor: secant steps after the march finds a crossing", between(1, 64)),
  };
  return fields;
}

}  // namespace

std::vector<ParamSpec> intersect_specs() {
  std::vector<ParamSpec> specs = specs_of(intersect_selection_fields());
  for (ParamSpec& knob : intersect_knob_specs()) specs.push_back(std::move(knob));
  for (ParamSpec& key : specs_of(cube_probe_fields())) specs.push_back(std::move(key));
  return specs;
}

bool cube_probe_key_applies(const std::string& key, Method method) {
  const bool parallax = method == Method::kParallaxCube;
  const bool distance = method == Method::kDistanceImpostor;
  if (key == "intersect.probe_offset") return parallax || distance;
  if (key == "intersect.proxy" || key == "intersect.proxy_scale") return parallax;
  if (key == "intersect.iterations") return distance;
  return true;
}

std::vector<ParamSpec> cube_probe_specs_read_by(Method method) {
  std::vector<ParamSpec> specs;
  for (const ParamSpec& spec : specs_of(cube_probe_fields()))
    if (cube_probe_key_applies("intersect." + spec.name, method)) specs.push_back(spec);
  return specs;
}

const FieldTable<MetricsSettings>& metrics_fields() {
  using S = MetricsSettings;
  static const FieldTable<S> fields = {
      field("ground_truth", &S::ground_truth,
            "trace Embree ground truth; without it only hits and time are recorded"),
      choice("truth", &S::truth, kTruths,
             "ground truth: Embree on the object's mesh, or the exact surfaces a procedural "
             "object or a glass torus tessellates (closed forms in double)"),
      field("reference_resolution", &S::reference_resolution,
            "width and height of the reference pinhole the band and hidden set come from, the "
            "same at every impostor resolution",
            between(64, 4096)),
      field("band_width", &S::band_width,
            "half width of the silhouette band, in band_unit (0: the edge texels alone)",
            between(0.0, 64.0)),
      choice("band_unit", &S::band_unit, kLengthUnits,
             "bounding_radii: of the object, the same at every resolution; texels: impostor "
             "pinhole texel footprints at the object's centre"),
      field("band_depth_jump", &S::band_depth_jump,
            "a depth step between neighbouring reference texels above this (bounding radii) is "
            "a band edge",
            above(0.0, 100.0)),
      field("hit_tolerance", &S::hit_tolerance,
            "a hit counts as covered within this distance of the truth, in hit_tolerance_unit "
            "(docs/metrics.md)",
            above(0.0, 1e6)),
      choice("hit_tolerance_unit", &S::hit_tolerance_unit, kLengthUnits,
             "bounding_radii: of the object, the same at every resolution; texels: impostor "
             "pinhole texel footprints at the object's centre"),
      field("capture_error", &S::capture_error,
            "also capture exactly through Embree to measure the raster capture's error"),
  };
  return fields;
}

const FieldTable<OutputSettings>& output_fields() {
  using S = OutputSettings;
  static const FieldTable<S> fields = {
      field("images", &S::images, "write EXR and PNG reflection images per point"),
  };
  return fields;
}

PointSettings read_point_settings(const std::map<std::string, ParamValue>& params) {
  PointSettings s;
  s.experiment = read_section(experiment_fields(), params, "experiment.");
  s.scene = read_section(scene_fields(), params, "scene.");
  s.eye_path = read_section(eye_path_fields(), params, "scene.eye_path.");
  s.motion = read_section(motion_fields(), params, "scene.motion.");
  s.impostor = read_section(impostor_fields(), params, "impostor.");
  s.metrics = read_section(metrics_fields(), params, "metrics.");
  s.outputs = read_section(output_fields(), params, "outputs.");
  s.intersect = read_section(intersect_selection_fields(), params, "intersect.");
  s.intersect.probe = read_section(cube_probe_fields(), params, "intersect.");
  s.intersect.knobs = intersect_params_from([&](const std::string& name) -> const ParamValue& {
    const auto it = params.find("intersect." + name);
    return it != params.end() ? it->second : knob_default(name);
  });
  return s;
}

}  // namespace occam
