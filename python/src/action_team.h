// The team of an environment (hunt.ParallelEnv, hunt.VectorEnv): its learning robots do what
// their actions say (python/src/agent_action.h), the others what the world's team strategy
// decides for them. With every robot learning the world's strategy is not built at all.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "hunt/strategy.h"
#include "hunt/world_spec.h"

namespace hunt::python {

// The commands of the learning robots for the next tick, in each robot's own frame, by
// robot index (file order). A learner without one stays.
class RobotCommands {
 public:
  explicit RobotCommands(const WorldSpec& spec);
  void set(int robot_index, const Command& local) { commands_[robot_index] = local; }
  const Command& local(int robot_index) const { return commands_[robot_index]; }
  // -1 for an id the world does not have.
  int index_of(int robot_id) const;

 private:
  std::vector<Command> commands_;
  std::unordered_map<int, int> index_;
};

// The state name a learner carries in the loop's records.
inline constexpr const char* kActionState = "act";

// Makes the team: `learner[i]` says whether robot i is driven by actions; `robot_sight` asks
// the loop for who sees which robot (the "robots" feature). `commands` must outlive it.
std::unique_ptr<Team> make_action_team(const WorldSpec& spec, const std::vector<bool>& learner,
                                       bool robot_sight, const RobotCommands& commands);

}  // namespace hunt::python
