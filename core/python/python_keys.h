#pragma once
// Keys given from Python, checked by the descriptor's own checks and planned into one point, as a
// descriptor without a sweep is. A key is spelled as in a descriptor ("impostor.resolution",
// "spoc.pole"); a call may take plain keyword names and place them in its section.
#include <functional>
#include <map>
#include <string>

#include <pybind11/pybind11.h>

#include "experiment/plan/plan.h"
#include "params/param.h"

namespace occam::python {

using Keys = std::map<std::string, ParamValue>;

// Sets `key` to the Python `value` (a bool, an integer, a number, a string or three numbers),
// checked and coerced as a descriptor's value is; a bad one raises KeyProblem.
void set_key(Keys& keys, const std::string& key, pybind11::handle value);

// A key given from Python as text; a KeyProblem if it is not a string.
std::string key_text(pybind11::handle key);

// Every keyword of `kwargs`, a plain name placed by `place` ("eye_resolution" -> "scene.eye_
// resolution"), a dotted one as it is.
void set_keywords(Keys& keys, const pybind11::kwargs& kwargs,
                  const std::function<std::string(const std::string&)>& place);

// `over` over `base`: a key both give with different values is a KeyProblem naming `what`.
Keys merged(const Keys& base, const Keys& over, const std::string& what);

// The one point `keys` plan to (schema defaults for the rest), its objects loaded once per
// process.
Point plan_point(const Keys& keys);

// The keys as a Python dict (vec3 as a tuple).
pybind11::dict keys_dict(const Keys& keys);
pybind11::object value_object(const ParamValue& value);

}  // namespace occam::python
