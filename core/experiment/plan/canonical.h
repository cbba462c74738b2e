#pragma once
// Canonical text of a point's parameters and poses, which its id and its stage keys hash: the same
// values always give the same text, whatever their order.
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "params/param.h"

namespace occam {

// `params` as canonical JSON, only the keys starting with `prefix` and none with an `except`.
std::string canonical_of(const std::map<std::string, ParamValue>& params,
                         const std::string& prefix = "",
                         const std::vector<std::string>& except = {});

// A pose matrix as JSON, column by column, each number round-tripping.
std::string pose_json(const glm::dmat4& m);

}  // namespace occam
