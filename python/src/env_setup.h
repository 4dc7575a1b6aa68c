// What an environment chose, fixed when it is built and shared by all its episodes
// (hunt.ParallelEnv and every episode of a hunt.VectorEnv): the world, who learns, what each
// learner observes (python/src/observation_layout.h), how its actions read
// (python/src/agent_action.h), the built-in rewards and the global state.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "python/src/agent_action.h"
#include "python/src/global_state.h"
#include "python/src/observation_layout.h"
#include "python/src/world_handle.h"

namespace hunt::python {

// The choices as Python gives them (checked by EnvSetup::make).
struct EnvOptions {
  std::vector<std::string> agents;          // the learners' names: robot_<id>, evader_0
  std::vector<std::string> robot_features;  // feature names (observation_layout.h)
  std::vector<std::string> evader_features;
  int k_robots = 2;
  bool normalize = false;  // observations and the state
  std::string action_mode = "turn_step";
  bool normalize_actions = false;
  double step_reward = -1.0;      // to each learning robot per tick
  double capture_reward = 100.0;  // to each learning robot at the capture
};

struct EnvSetup {
  // Throws std::invalid_argument for an unknown or repeated agent, a learner that is not a
  // step agent, an unknown feature or mode, or a non-finite reward.
  static std::shared_ptr<EnvSetup> make(const WorldHandle& world, const EnvOptions& options);

  WorldHandle world;
  EnvOptions options;
  std::vector<std::string> agent_names;    // every agent, robots in file order then evader_0
  std::vector<int> learners;               // agent indices of the learners, ascending
  std::vector<ObservationLayout> layouts;  // per learner
  std::vector<ActionBounds> bounds;        // per learner
  ActionMode mode = ActionMode::TurnStep;
  std::vector<bool> robot_learns;  // per robot index
  bool evader_learns = false;
  bool robot_sight = false;  // a learning robot observes "robots"
  GlobalState state;
  int obs_size = 0;  // the largest learner's observation

  int robots() const { return static_cast<int>(robot_learns.size()); }
};

}  // namespace hunt::python
