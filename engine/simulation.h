// The simulation loop over small interfaces. Per tick:
//   scripted events → sense → decide (team and evader) → direction optimization →
//   actuate → physics step → record → check capture / timeout.
// Strategies see views (include/hunt/observation.h), never the physics engine.
//
// Noise (the LILCS paper's motivation; docs/worlds.md "Noise"): optional wheel slip on the executed
// turn-and-step and Gaussian perception noise on measured positions, both read from the
// team's parameters `slip_sigma` and `sense_sigma` (default 0). With slip, global-frame
// strategies see dead-reckoned *believed* poses (RobotObs::pose) and everything perceived
// is placed in the world through them; local views are relative and only carry the
// commanded motion as the robot's own last motion. With both sigmas 0 nothing of this
// runs and the loop behaves exactly as without noise.
#pragma once

#include <atomic>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/noise_model.h"
#include "engine/physics.h"
#include "hunt/recorder.h"
#include "hunt/sim_state.h"
#include "hunt/strategy.h"
#include "hunt/strategy_catalog.h"
#include "hunt/world_spec.h"

namespace hunt {

// What the loop runs over. What the loop needs of the team (whether its robots' mutual
// sight is sensed, whether capture applies) it asks the team strategy itself, once, when
// the simulation is built.
struct SimulationParts {
  Physics* physics = nullptr;
  Team* team = nullptr;  // a TeamStrategy or a LocalTeam
  EvaderStrategy* evader = nullptr;
  const MotionPlanner* planner = nullptr;
};

class Simulation {
 public:
  // `spec` and the parts must outlive the simulation.
  Simulation(const WorldSpec& spec, uint64_t seed, SimulationParts parts);

  // Everything of the loop that evolves; a copy of it, with the physics world's and the
  // strategies' own snapshots, is a complete snapshot of the episode (restore()).
  const SimState& state() const { return state_; }
  bool done() const { return state_.outcome != Outcome::Running; }
  // Records the initial state (step 0) and checks capture there.
  void start(Recorder* recorder);
  // One tick; no-op when done.
  void tick(Recorder* recorder);
  // The first part of the next tick, done now: its scripted events applied and every agent
  // sensed, so that state().perception and the views are what that tick decides on (what an
  // environment observes between ticks). The tick then goes on from there: calling this
  // changes nothing of what the run computes. Once done it only senses (what the agents
  // perceive at the end). No-op when already prepared.
  void prepare_tick();
  // start() then tick() until done; returns the outcome. With `cancel`, it is read once
  // before each tick and the loop stops when it is set (a batch abandoning its episodes on a
  // second Ctrl-C): the outcome is then Running and the episode unfinished.
  Outcome run(Recorder* recorder, const std::atomic<bool>* cancel = nullptr);
  // Puts back a state() of a simulation of the same spec (and seed). The parts must be in
  // the matching state too (the physics world restored from its snapshot taken with this
  // state, the strategies cloned then): the next tick() then computes exactly what the
  // original's did. Throws std::invalid_argument when `s` does not fit the spec (other
  // agents, other stream or perception counts).
  void restore(const SimState& s);

  // What the loop asked the team strategy when it was built.
  bool capture_applies() const { return capture_applies_; }
  bool senses_robot_visibility() const { return robots_see_all_; }

  // Views as the strategies receive them (exposed for tests).
  TeamView team_view() const;
  LocalView local_view(int robot_index) const;
  EvaderView evader_view() const;

  const NoiseModel& noise() const { return noise_; }
  // The pose a robot's odometry believes (dead reckoning of its commanded motions); the
  // true pose when slip_sigma is 0, since only slip makes the two differ.
  const Pose& believed_pose(int robot_index) const;
  // The turn and step last commanded to an agent (what it believes it executed); the
  // executed motion is SimState::agents[i].motion.
  const Motion& commanded_motion(int agent_index) const {
    return state_.agents[agent_index].commanded;
  }

 private:
  void apply_events();
  // No robot's disc overlaps the evader's at p (where a scripted teleport would put it).
  bool evader_fits_at(const Vec2& p) const;
  void fill_team_view(TeamView& v) const;
  void sense();
  Motion plan_motion(int agent, const Command& cmd, bool local_frame) const;
  void actuate(int agent, const Command& cmd, bool local_frame);
  void check_capture();
  void draw_sense_noise();
  Motion slip(int robot, const Motion& commanded, double radius, double& drift);
  // This tick's perception noise on robot i's measurement of agent j (zero if unseen).
  Vec2 sense_noise(int i, int j) const;
  // Where robot i's measurement of agent j puts j in the world, through i's believed pose.
  Vec2 perceived_world(int i, int j) const;

  // Fixed when built: the spec, the parts and what they need.
  const WorldSpec& spec_;
  SimulationParts parts_;
  NoiseModel noise_;
  TeamStrategy* global_team_ = nullptr;  // exactly one of these two is the team
  LocalTeam* local_team_ = nullptr;
  bool robots_see_all_ = false;  // sense who sees which robot (local teams and teams that ask)
  bool team_sight_ = false;      // fill RobotObs::sees_robots (the team reads it)
  bool capture_applies_ = true;  // test the evader's capture condition
  std::unordered_map<int, int> robot_index_;  // robot id -> index in spec.robots

  SimState state_;

  // Scratch, rewritten in full each tick before it is read (so never part of a snapshot):
  TeamView team_view_;               // the view handed to a global team, buffers reused
  std::vector<Vec2> prev_position_;  // positions at the start of the tick
  bool evader_sensed_ = false;       // the evader's perception is of the world as it is now
};

}  // namespace hunt
