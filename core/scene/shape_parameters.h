#pragma once
// The parameters of the procedural objects' shapes: the [shape] section of a descriptor
// (torus radii and axis, the two spheres' centres and radii, box sizes, the tessellation level),
// so a scene from a paper can be rebuilt as it was. Each object reads only its own keys. Sizes
// are world units, kept as given (not rescaled, so the analytic truth is the same surface); the
// defaults keep each object about the unit sphere, where mesh files are scaled.
#include <map>
#include <string>
#include <vector>

#include "params/param.h"

namespace occam {

// The [shape] keys, with their defaults (the shapes as occam has always built them).
const ParamTable& shape_parameters();

// Values by key without the section ("torus_minor"), each where it was given; a key left out
// takes its default.
class ShapeParams {
 public:
  ShapeParams() = default;
  explicit ShapeParams(std::map<std::string, LocatedValue> values) : values_(std::move(values)) {}

  double number(const std::string& key) const;
  int64_t integer(const std::string& key) const;
  glm::dvec3 vec3(const std::string& key) const;
  // A located error for `key`: "key 'shape.<key>' = <value>: <what>; expected <expected>".
  const std::map<std::string, LocatedValue>& values() const { return values_; }
  [[noreturn]] void fail(const std::string& key, const std::string& what,
                         const std::string& expected) const;

 private:
  const ParamValue& at(const std::string& key) const;
  std::map<std::string, LocatedValue> values_;
};

// The [shape] keys an object reads (procedural:<name>); empty for meshes and shapes without
// parameters.
std::vector<std::string> shape_keys(const std::string& object);
// The objects that read `key`, as procedural:<name>, for messages.
std::vector<std::string> objects_reading(const std::string& key);

}  // namespace occam
