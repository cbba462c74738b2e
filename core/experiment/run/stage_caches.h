#pragma once
// One run's stage outputs, stage by stage and key by key as the plan keys them: each key's
// output is built once, and its build counted for every stage that runs under that key (the
// rays' run is the refraction's and, where traced, the truth's too).
#include <any>
#include <array>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "experiment/plan/plan.h"

namespace occam {

class StageCaches {
 public:
  // `stage`'s output for frame `f` of `p`, under the frame's key, made by `build` (a unique_ptr)
  // once.
  template <class Output, class Build>
  Output& get(StageId stage, const Point& p, const Frame& f, StageCounts& ran, Build&& build) {
    return get<Output>(stage, f.key(stage), p, f, ran, std::forward<Build>(build));
  }
  // The same under `key`.
  template <class Output, class Build>
  Output& get(StageId stage, const std::string& key, const Point& p, const Frame& f,
              StageCounts& ran, Build&& build) {
    std::any& slot = outputs_[size_t(stage)][key];
    if (!slot.has_value()) {
      slot = std::shared_ptr<Output>(build());
      count_runs_under(key, p, f, ran);
    }
    return *std::any_cast<std::shared_ptr<Output>&>(slot);
  }

 private:
  static void count_runs_under(const std::string& key, const Point& p, const Frame& f,
                               StageCounts& ran) {
    for (const StageDef& stage : stage_table())
      if (stage.make_key && stage_key(stage, p.settings, f) == key) ++ran[stage.id];
  }

  std::array<std::map<std::string, std::any>, kStageCount> outputs_;
};

}  // namespace occam
