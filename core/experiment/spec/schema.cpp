#include "experiment/spec/schema.h"

#include "experiment/spec/point_settings.h"
#include "scene/shape_parameters.h"

namespace occam {
namespace {

template <class S>
ParamTable table_of(const FieldTable<S>& fields) {
  return ParamTable(specs_of(fields));
}

}  // namespace

const std::vector<SchemaSection>& experiment_schema() {
  static const std::vector<SchemaSection> schema = {
      {"experiment", table_of(experiment_fields())},
      {"scene", table_of(scene_fields())},
      // Written [scene.eye_path] in a descriptor; its keys are scene.eye_path.<key>.
      {"scene.eye_path", table_of(eye_path_fields())},
      // Written [scene.motion]; its keys are scene.motion.<key>.
      {"scene.motion", table_of(motion_fields())},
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

std::vector<std::string> schema_section_names() {
  std::vector<std::string> names;
  for (const SchemaSection& s : experiment_schema())
    if (s.name.find('.') == std::string::npos) names.push_back(s.name);
  return names;
}

const SchemaSection* find_section(const std::string& name) {
  for (const SchemaSection& s : experiment_schema())
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace occam
