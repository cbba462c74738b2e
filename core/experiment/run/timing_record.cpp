#include "experiment/run/timing_record.h"

#include "store/columns.h"

namespace occam {
namespace {

consteval std::string_view key(const Column& column) {
  return key_in(column, "timing.");
}

}  // namespace

nlohmann::json timing_record(const MarginalCostOptions& options) {
  return {{key(column::kTimingMinBatchMs), options.min_batch_ms},
          {key(column::kTimingRepeats), options.repeats},
          {key(column::kTimingMaxRays), options.max_rays}};
}

bool timed_at_least(const nlohmann::json& point, const MarginalCostOptions& asked) {
  const auto t = point.find("timing");
  if (t == point.end() || !t->is_object()) return false;
  const auto number = [&](std::string_view name) {
    const auto v = t->find(name);
    return v != t->end() && v->is_number() ? v->get<double>() : -1.0;
  };
  return number(key(column::kTimingMinBatchMs)) >= asked.min_batch_ms &&
         number(key(column::kTimingRepeats)) >= double(asked.repeats) &&
         number(key(column::kTimingMaxRays)) >= double(asked.max_rays);
}

}  // namespace occam
