// What a Python strategy's decide() returns, read into the engine's decisions
// (include/hunt/decision.h): hunt.TeamDecision (or a bare n×2 array of ideal positions),
// hunt.RobotDecision and hunt.EvaderDecision (python/hunt/decisions.py). Anything malformed
// is a ValueError or TypeError naming the field and the robot, raised to the caller of the
// step (a batch or the command line: exit status 1, as any failing strategy).
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "hunt/decision.h"
#include "hunt/observation.h"

namespace hunt::python {

// What the reading needs to know of the strategy: its name for messages and the state name
// robots carry when it gives none, and how many extra trace columns it declared.
struct DecisionRules {
  std::string who;            // "the Python team strategy 'ring'", for messages
  std::string default_state;  // when the decision names no state
  size_t extra_columns = 0;
};

// With the GIL held. Targets in the world frame.
TeamDecision team_decision(const pybind11::handle& out, const TeamView& view,
                           const DecisionRules& rules);
// One robot of a local team: targets and the ideal point in the robot's own frame (the loop
// converts). `kinematics`: the robot's.
AgentDecision robot_decision(const pybind11::handle& out, const LocalView& view,
                             Kinematics kinematics, const DecisionRules& rules);
// Targets in the world frame (as the evader's view is), turned into the evader's own frame,
// which the loop reads the evader's commands in.
EvaderDecision evader_decision(const pybind11::handle& out, const EvaderView& view,
                               const DecisionRules& rules);

// Why `name` cannot be a state name (trace.csv's unquoted `state` column), or "".
std::string state_name_problem(const std::string& name);

}  // namespace hunt::python
