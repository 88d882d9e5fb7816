#include "lookout/experiments/eval/eval_run.hpp"

#include <algorithm>
#include <atomic>
#include <thread>

#include "lookout/sim/ros_map.hpp"

namespace lookout::experiments {

std::vector<PoseVerdict> runEval(const EvalPlan& plan) {
  std::vector<PoseVerdict> all;
  for (std::size_t m = 0; m < plan.maps.size(); ++m) {
    const EvalMap& map = plan.maps[m];
    const sim::DistanceField field(sim::loadRosMap(map.path));
    const std::vector<sim::Pose2> poses = samplePoses(field, plan.poses, plan.seed + 7919 * m, map.path, 0.34, map.areas);
    std::vector<PoseVerdict> verdicts(poses.size());
    std::atomic<std::size_t> next{0};
    auto work = [&] {
      const perception::Perception perception(plan.perception, field);
      for (std::size_t i = next++; i < poses.size(); i = next++) {
        verdicts[i] = judgePose(perception, field, poses[i], plan.rules);
        verdicts[i].map_set = map.set;
        verdicts[i].map = map.name;
      }
    };
    const int jobs = std::max(1, std::min<int>(plan.jobs, static_cast<int>(poses.size())));
    std::vector<std::thread> threads;
    for (int j = 1; j < jobs; ++j) threads.emplace_back(work);
    work();
    for (auto& t : threads) t.join();
    all.insert(all.end(), std::make_move_iterator(verdicts.begin()), std::make_move_iterator(verdicts.end()));
  }
  return all;
}

}  // namespace lookout::experiments
