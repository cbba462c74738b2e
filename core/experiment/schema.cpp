#include "experiment/schema.h"

#include "intersect/intersect_params.h"
#include "intersect/method.h"
#include "scene/object_source.h"
#include "scene/shape_parameters.h"
#include "util/suggest.h"

namespace occam {
namespace {

ParamSpec choice(const char* name, const char* def, std::vector<std::string> choices,
                 const char* doc) {
  ParamSpec s{name, ParamType::kString, std::string(def), doc};
  s.choices = std::move(choices);
  return s;
}

std::vector<std::string> method_names() {
  std::vector<std::string> names;
  for (Method m : kAllMethods) names.emplace_back(method_name(m));
  return names;
}

// The method, the device, then every knob of intersect/intersect_params.h.
ParamTable intersect_table() {
  std::vector<ParamSpec> specs = {
      choice("method", "curve", method_names(), "intersection method"),
      choice("device", "vulkan", {"vulkan", "cpu"}, "where the method runs"),
  };
  for (ParamSpec& knob : intersect_knob_specs()) specs.push_back(std::move(knob));
  return ParamTable(std::move(specs));
}

}  // namespace

const std::vector<SchemaSection>& experiment_schema() {
  static const std::vector<SchemaSection> schema = {
      {"experiment",
       ParamTable({
           {"name", ParamType::kString, std::string(), "results go to results/<name>/"},
           {"seed", ParamType::kInt, int64_t(12111), "seed for anything random", 0, 4294967295.0},
           {"description", ParamType::kString, std::string(),
            "the question the experiment answers"},
       })},
      {"scene",
       ParamTable({
           {"object", ParamType::kString, std::string("assimp:PLY/Wuson.ply"),
            "mesh file, assimp:<path>, or procedural:<" + join(procedural_object_names(), "|") +
                ">; a mesh is scaled to bounding radius 1 at the origin, a procedural object "
                "sized by [shape] (about the unit sphere by default)"},
           {"reflector", ParamType::kString, std::string("sphere"),
            "reflector shape: sphere, plane, torus, or an object as scene.object takes (a mesh "
            "file, assimp:<path>, procedural:<name>) scaled to reflector_radius about "
            "reflector_center"},
           {"reflector_center", ParamType::kVec3, glm::dvec3(2.2, 0, 0),
            "reflector centre, bounding radii"},
           {"reflector_radius", ParamType::kFloat, 0.8, "reflector radius (plane: half side)", 0.0,
            1e6, true},
           {"eye", ParamType::kVec3, glm::dvec3(0.8, 1.5, 2.0),
            "eye position; it looks at the specular point, or for refract rays at the reflector's "
            "centre (default: one per reflector shape that sees the object in it, this one for "
            "the sphere; for refract rays one beyond the glass, reflect/reflector_setup.h)"},
           {"eye_fov_y_deg", ParamType::kFloat, 12.0, "eye field of view, degrees", 0.0, 179.0,
            true},
           {"eye_resolution", ParamType::kInt, int64_t(256), "eye image width and height", 8, 4096},
           choice("rays", "reflect", {"reflect", "refract"}, "secondary ray type"),
           {"eta", ParamType::kFloat, 1.0 / 1.5, "relative index of refraction for refract rays",
            0.0, 10.0, true},
           choice("exit", "single", {"single", "exact", "back_search", "wyman05", "tir_k"},
                  "where refract rays leave the glass: single bends them once at the entry (no "
                  "exit surface); exact follows them through the solid reflector (index 1 / eta) "
                  "and out; back_search searches the glass's back-face map along the refracted "
                  "ray; wyman05 blends the thickness along the eye ray and along the normal "
                  "(Wyman 2005); tir_k marches the front and back face maps, reflecting inside up "
                  "to max_bounces times (Davis & Wyman 2007); read only with rays = \"refract\""),
           {"back_face_resolution", ParamType::kInt, int64_t(256),
            "back_search, wyman05 and tir_k: the face maps' width and height, a pinhole at the "
            "eye (read only with those exits)",
            8, 8192},
           {"face_map_camera", ParamType::kString, std::string("pinhole"),
            "back_search, wyman05 and tir_k: the registered camera the face maps are captured "
            "through, at the eye and fitted to the glass, with the descriptor's keys of that "
            "camera ([camera.<name>], sweeps; read only with those exits)"},
           choice("face_map_capture", "exact", {"exact", "raster"},
                  "how the face maps are captured: exact (Embree along each texel's ray) or "
                  "raster (Vulkan, by depth peeling; the camera must declare raster capture)"),
           {"face_layer_pairs", ParamType::kInt, int64_t(1),
            "tir_k: the spans of glass along each face-map texel's ray it captures (front and "
            "back faces of each; 1 as in Davis & Wyman 2007, more for glass the eye sees through "
            "several times; read only with scene.exit = \"tir_k\")",
            1, 8},
           {"max_bounces", ParamType::kInt, int64_t(4),
            "total internal reflections an exact path through the glass may take, and those "
            "tir_k follows; one more ends it (read only with rays = \"refract\")",
            0, 1000},
       })},
      // Written [scene.eye_path] in a descriptor; its keys are scene.eye_path.<key>.
      {"scene.eye_path",
       ParamTable({
           choice("kind", "none", {"none", "orbit", "dolly", "line", "list"},
                  "how the eye moves over the point's frames; the impostor is placed for "
                  "scene.eye and captured once for all of them"),
           {"frames", ParamType::kInt, int64_t(16),
            "frames of an orbit, dolly or line, first and last included", 1, 1024},
           {"from_deg", ParamType::kFloat, 0.0,
            "orbit: first angle about the axis, degrees (0 is scene.eye)", -360.0, 360.0},
           {"to_deg", ParamType::kFloat, 90.0, "orbit: last angle about the axis, degrees", -360.0,
            360.0},
           {"axis", ParamType::kVec3, glm::dvec3(0.0),
            "orbit: the axis through the reflector centre; [0, 0, 0]: the one perpendicular to "
            "scene.eye's offset nearest to world up, so the orbit's angle is the eye angle"},
           {"from_scale", ParamType::kFloat, 0.75,
            "dolly: first eye distance from the reflector centre, in multiples of scene.eye's", 0.0,
            100.0, true},
           {"to_scale", ParamType::kFloat, 1.5, "dolly: last eye distance, in the same multiples",
            0.0, 100.0, true},
           {"end", ParamType::kVec3, glm::dvec3(0.0),
            "line: the last eye (the first is scene.eye); required for a line"},
           {"positions", ParamType::kString, std::string(),
            "list: the eyes, [[x, y, z], ...] (or the text \"[x, y, z], [x, y, z]\"); required "
            "for a list"},
       })},
      // Written [scene.motion]; its keys are scene.motion.<key>.
      {"scene.motion",
       ParamTable({
           choice("kind", "none", {"none", "rigid", "wobble"},
                  "rigid: the object turns and moves over the point's frames; wobble: its "
                  "surface ripples along its normals (time is the frame index); each frame's "
                  "ground truth is traced on the moved object"),
           {"frames", ParamType::kInt, int64_t(16), "frames, first and last included", 1, 1024},
           {"translate", ParamType::kVec3, glm::dvec3(0.0),
            "the object's displacement at the last frame, bounding radii"},
           {"axis", ParamType::kVec3, glm::dvec3(0, 1, 0),
            "the axis through the object's centre it turns about"},
           {"rotate_deg", ParamType::kFloat, 0.0, "the object's turn at the last frame, degrees",
            -3600.0, 3600.0},
           {"amplitude", ParamType::kFloat, 0.05,
            "wobble: the ripple's amplitude along the normals, bounding radii", 0.0, 1.0},
           {"wavenumber", ParamType::kFloat, 6.0,
            "wobble: the ripple's wavenumber along y, radians per bounding radius", 0.0, 1000.0},
           {"rate", ParamType::kFloat, 0.3, "wobble: the ripple's phase step, radians per frame",
            -100.0, 100.0},
       })},
      // Read by procedural objects only, each its own keys (scene/shape_parameters.h).
      {"shape", shape_parameters()},
      {"impostor",
       ParamTable({
           {"camera", ParamType::kString, std::string("pinhole"),
            "camera model (see occam cameras)"},
           {"resolution", ParamType::kInt, int64_t(256), "impostor width and height", 8, 8192},
           choice("capture", "raster", {"raster", "exact"},
                  "raster on Vulkan, or exact through Embree"),
           choice("capture_policy", "once", {"once", "every_frame", "every_k", "on_error"},
                  "when a point with several frames captures again: at its first frame only, at "
                  "every frame, every capture_every_k frames, or when the object has moved more "
                  "than capture_on_error_texels in the impostor since its last capture"),
           {"capture_every_k", ParamType::kInt, int64_t(4),
            "capture_policy = \"every_k\": frames between captures", 1, 1024},
           {"capture_on_error_texels", ParamType::kFloat, 2.0,
            "capture_policy = \"on_error\": the object's largest motion in the impostor image "
            "since the last capture, texels, past which a frame captures again",
            0.0, 1e6},
       })},
      {"intersect", intersect_table()},
      {"metrics",
       ParamTable({
           {"ground_truth", ParamType::kBool, true,
            "trace Embree ground truth; without it only hits and time are recorded"},
           choice("truth", "embree", {"embree", "analytic"},
                  "ground truth: Embree on the object's mesh, or the exact surfaces a procedural "
                  "object tessellates (closed forms in double)"),
           {"band_px", ParamType::kInt, int64_t(2),
            "half width of the silhouette band, reference texels", 0, 64},
           {"band_depth_jump", ParamType::kFloat, 0.1,
            "a depth step between neighbouring reference texels above this (bounding "
            "radii) is a band edge",
            0.0, 100.0, true},
           {"hit_tolerance", ParamType::kFloat, 2.0,
            "a hit counts as covered within this distance of the truth (docs/metrics.md)", 0.0, 1e6,
            true},
           choice("hit_tolerance_unit", "texels", {"texels", "bounding_radii"},
                  "texels: reference pinhole texel footprints at the object's centre"),
           {"capture_error", ParamType::kBool, true,
            "also capture exactly through Embree to measure the raster capture's error"},
       })},
      {"outputs",
       ParamTable({
           {"images", ParamType::kBool, true, "write EXR and PNG reflection images per point"},
       })},
  };
  return schema;
}

const SchemaSection* section_of_key(const std::string& key) {
  const SchemaSection* best = nullptr;
  for (const SchemaSection& s : experiment_schema())
    if (key.size() > s.name.size() + 1 && key.compare(0, s.name.size(), s.name) == 0 &&
        key[s.name.size()] == '.' && (!best || s.name.size() > best->name.size()))
      best = &s;
  return best;
}

const SchemaSection* find_section(const std::string& name) {
  for (const SchemaSection& s : experiment_schema())
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace occam
