#include "experiment/schema.h"

#include "experiment/point_settings.h"
#include "scene/shape_parameters.h"
#include "util/suggest.h"

namespace occam {
namespace {

template <class S>
ParamTable table_of(const FieldTable<S>& fields) {
  return ParamTable(specs_of(fields));
}

ParamSpec choice(const char* name, const char* def, std::vector<std::string> choices,
                 const char* doc) {
  ParamSpec s{name, ParamType::kString, std::string(def), doc};
  s.choices = std::move(choices);
  return s;
}

}  // namespace

const std::vector<SchemaSection>& experiment_schema() {
  static const std::vector<SchemaSection> schema = {
      {"experiment", table_of(experiment_fields())},
      {"scene", table_of(scene_fields())},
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
      {"impostor", table_of(impostor_fields())},
      {"intersect", ParamTable(intersect_specs())},
      {"metrics", table_of(metrics_fields())},
      {"outputs", table_of(output_fields())},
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
