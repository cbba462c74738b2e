#pragma once
// MethodMetrics as JSON, the one format results files and reports read.
#include <nlohmann/json.hpp>

#include "metrics/reflection_metrics.h"

namespace occam {

nlohmann::json to_json(const MethodMetrics& m);

}  // namespace occam
