#include "cluster/queue_view.h"

#include <map>
#include <set>

#include "experiment/plan/shard.h"

namespace occam {

QueueView queue_view(const std::filesystem::path& dir, const Plan& plan,
                     const std::vector<ArrayRecord>& arrays) {
  QueueView view;
  view.running.assign(plan.points.size(), false);
  view.queued.assign(plan.points.size(), false);
  if (arrays.empty()) return view;
  std::map<std::string, const ArrayRecord*> by_id;
  for (const ArrayRecord& a : arrays) by_id[a.job_id] = &a;
  std::map<size_t, std::set<size_t>> running, queued;  // shard count -> shards
  for (const TaskState& t : queued_tasks(dir.filename().string(), &view.note, &view.squeue_failed))
    if (auto it = by_id.find(t.job_id); it != by_id.end())
      (t.state == "RUNNING" ? running : queued)[it->second->shards].insert(it->second->offset +
                                                                           t.task);
  std::map<size_t, std::vector<size_t>> shard_of;  // per shard count, as the tasks divide
  for (const ArrayRecord& a : arrays)
    if (!shard_of.count(a.shards)) shard_of[a.shards] = assign_shards(plan, a.shards);
  auto held = [&](const std::map<size_t, std::set<size_t>>& tasks, size_t point) {
    for (const auto& [count, shards] : tasks)
      if (shards.count(shard_of.at(count)[point])) return true;
    return false;
  };
  for (size_t i = 0; i < plan.points.size(); ++i) {
    view.running[i] = held(running, i);
    view.queued[i] = !view.running[i] && held(queued, i);
  }
  return view;
}

}  // namespace occam
