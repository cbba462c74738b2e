#pragma once
// Planning's view of the [shape] section (scene/shape_parameters.h): each point's object reads
// only its own keys, and a key the user gave must size some point's object.
#include <map>
#include <string>

#include "experiment/plan/plan.h"
#include "experiment/spec/descriptor.h"
#include "scene/shape_parameters.h"

namespace occam {

// Whether `object` reads the [shape] key `key` ("shape.torus_minor").
bool reads_shape_key(const std::string& object, const std::string& key);
// The point's [shape] keys that its object reads, each where it was given.
ShapeParams shape_of(const std::map<std::string, LocatedValue>& located, const std::string& object);
// A [shape] key the descriptor gives that no point's object reads: an error at its line.
void check_shape_keys_apply(const Descriptor& d, const Plan& plan);

}  // namespace occam
