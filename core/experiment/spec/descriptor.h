#pragma once
// Experiment descriptors (TOML): base values and sweep axes, every key typed, checked and located.
//
//   [experiment] name, seed, description     [scene] object, reflector, eye, rays, ...
//   [impostor] camera, resolution, capture   [intersect] method, device, stride_px, ...
//   [metrics] ground_truth, band_width       [outputs] images
//   [camera.<name>] that camera's parameters
//   [sweep]  "section.key" = [values] | { range = [start, stop, step] } | { log = [start, stop, n]
//   }
//   [[sweep.zip]]  axes that vary together (equal lengths)
#include <map>
#include <string>
#include <vector>

#include "params/param.h"

namespace occam {

struct SweepAxis {
  std::vector<std::string> keys;                  // one key, or several for a zip group
  std::vector<std::vector<LocatedValue>> values;  // values[i][k]: the i-th value of keys[k]
  SourceLocation where;
};

struct Descriptor {
  std::string file;
  std::string text;  // the file as read, for the manifest
  std::string name;
  std::map<std::string, LocatedValue> base;  // "section.key" or "<camera>.key"
  std::vector<SweepAxis> axes;
};

Descriptor read_descriptor(const std::string& file);
// The same from the descriptor's text; `file` names it in messages.
Descriptor parse_descriptor(const std::string& text, const std::string& file);

// "camera.<name>.<key>" (the descriptor's [camera.<name>] table spelled as one key) as
// "<name>.<key>"; any other key as it is.
std::string canonical_key(const std::string& key);

// Checks one key and value against the schema or the camera's table; returns the value coerced to
// the declared type. Errors are located at `where`.
ParamValue check_key(const std::string& key, const ParamValue& value, const SourceLocation& where);

// The name if it is a plain folder name (results go to <root>/<name>), else an Error at `where`.
std::string checked_experiment_name(const std::string& name, const SourceLocation& where);

// --set key=value: replaces a base value, or the key's sweep axis if it is swept (inside a
// [[sweep.zip]] group, the group goes on with its other keys).
void apply_override(Descriptor& d, const std::string& key, const ParamValue& value,
                    const SourceLocation& where);

}  // namespace occam
