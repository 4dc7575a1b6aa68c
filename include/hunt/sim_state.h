// The evolving state of one episode (like MuJoCo's mjData): everything that changes
// during a run lives here; the WorldSpec it was built from never changes.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include "hunt/decision.h"
#include "hunt/geometry.h"
#include "hunt/motion.h"
#include "hunt/rng.h"
#include "hunt/world_spec.h"

namespace hunt {

struct AgentState {
  int id = 0;
  Role role = Role::Robot;
  Pose pose;
  bool failed = false;
  Vec2 velocity = Vec2::Zero();  // displacement over the last tick / dt
  Motion motion;                 // the turn and step executed in the last tick (Step kinematics)
  double u[4] = {0, 0, 0, 0};    // last controls u1..u4 (seed 002 eq. 1)
};

struct SimState {
  int tick = 0;                     // ticks completed
  std::vector<AgentState> agents;   // robots in world-file order, then the evader
  Outcome outcome = Outcome::Running;
  std::optional<int> capture_step;
  int collisions = 0;               // contacts Box2D reported (agent–agent, agent–obstacle)
  double min_clearance = std::numeric_limits<double>::infinity();
  // Per scripted event (WorldSpec::events, in their order): the tick it was applied, 0 while
  // it waits (a teleport onto a robot waits until the spot is free), -1 when a later
  // teleport came first and replaced it.
  std::vector<int> event_applied_at;
  std::vector<Rng> robot_rng;       // one stream per robot, keyed by its id
  Rng evader_rng;

  int evader_index() const { return static_cast<int>(agents.size()) - 1; }
  const AgentState& evader() const { return agents.back(); }
};

}  // namespace hunt
