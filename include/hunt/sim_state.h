// The evolving state of one episode (like MuJoCo's mjData): everything of the loop that
// changes during a run lives here, so a copy of it is a complete snapshot of the loop; the
// WorldSpec it was built from never changes. (The physics world's bodies and contacts and
// the strategies' memories are snapshotted by their owners: Physics::snapshot(),
// Team::clone().)
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include "hunt/decision.h"
#include "hunt/geometry.h"
#include "hunt/motion.h"
#include "hunt/rng.h"
#include "hunt/sensing.h"
#include "hunt/world_spec.h"

namespace hunt {

struct AgentState {
  int id = 0;
  Role role = Role::Robot;
  Pose pose;
  bool failed = false;
  Vec2 velocity = Vec2::Zero();  // displacement over the last tick / dt
  Motion motion;                 // the turn and step executed in the last tick (Step kinematics)
  // The kinematic controls applied in the last tick, after clamping to the agent's limits
  // (Command::controls): differential drive (forward speed, turn rate), omni (speed,
  // direction); zero for turn-and-step agents.
  double controls[2] = {0, 0};
  // The turn and step last commanded (what the agent believes it executed; equal to
  // `motion` without wheel slip).
  Motion commanded;
  // Robots: the pose odometry believes (dead reckoning of the commanded motions). The loop
  // keeps it up to date only under wheel slip; otherwise the true pose stands for it.
  Pose belief;
};

// What an agent perceived when the loop last sensed (the start of the tick, and the
// evader again at the capture test): what its views are made of.
struct Perception {
  SectorScan scan;
  std::vector<int> visible;  // agent indices it sees, ascending
  bool sees_evader = false;  // robots only
  // Perception noise on each measurement, one per `visible` entry (sense_sigma > 0 only).
  std::vector<Vec2> sense_noise;
};

struct SimState {
  int tick = 0;                    // ticks completed
  std::vector<AgentState> agents;  // robots in world-file order, then the evader
  Outcome outcome = Outcome::Running;
  std::optional<int> capture_step;
  // The first tick a working robot had the evader in view when it decided (sensed at the tick's
  // start); none while no robot has seen it. A fact of the run, not of any strategy.
  std::optional<int> first_seen;
  int collisions = 0;  // contacts Box2D reported (agent–agent, agent–obstacle)
  double min_clearance = std::numeric_limits<double>::infinity();
  // Per scripted event (WorldSpec::events, in their order): the tick it was applied, 0 while
  // it waits (a teleport onto a robot waits until the spot is free), -1 when a later
  // teleport came first and replaced it.
  std::vector<int> event_applied_at;
  std::vector<Rng> robot_rng;  // one stream per robot, keyed by its id
  Rng evader_rng;
  std::vector<Rng> noise_rng;          // per robot: Rng(seed, kNoiseStreamBase + id)
  std::vector<Perception> perception;  // per agent, indexed like `agents`
  // The next tick's scripted events are applied and `perception` is what it decides on
  // (Simulation::prepare_tick); that tick then does not apply or sense again.
  bool prepared = false;

  int evader_index() const { return static_cast<int>(agents.size()) - 1; }
  const AgentState& evader() const { return agents.back(); }
};

}  // namespace hunt
