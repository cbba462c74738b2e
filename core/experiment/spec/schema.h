#pragma once
// The keys an experiment descriptor may hold, section by section, with their types, defaults and
// ranges. Camera parameters are not listed here: "<camera>.<key>" is checked by that camera's
// own table.
#include <string>
#include <vector>

#include "params/param.h"

namespace occam {

struct SchemaSection {
  std::string name;  // "scene", "impostor", ...
  ParamTable table;
};

const std::vector<SchemaSection>& experiment_schema();
const SchemaSection* find_section(const std::string& name);
// The top-level sections ([scene.eye_path] is in [scene]): with the cameras' names, the sections
// a "section.key" can name.
std::vector<std::string> schema_section_names();
// The section a "section.key" belongs to, the longest that prefixes it ("scene.eye_path.frames"
// is in [scene.eye_path], "scene.eye" in [scene]); null for camera keys.
const SchemaSection* section_of_key(const std::string& key);

}  // namespace occam
