// The simulation loop over small interfaces. Per tick:
//   scripted events → sense → decide (team and evader) → direction optimization →
//   actuate → physics step → record → check capture / timeout.
// Strategies see views (include/hunt/observation.h), never the physics engine.
//
// Noise (seed 001's motivation; docs/worlds.md "Noise"): optional wheel slip on the executed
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

#include "core/physics.h"
#include "hunt/recorder.h"
#include "hunt/sim_state.h"
#include "hunt/strategy.h"
#include "hunt/strategy_catalog.h"
#include "hunt/world_spec.h"

namespace hunt {

// The loop's noise model, from the team strategy's parameters (keys absent = 0).
struct NoiseModel {
  static constexpr const char* kSlipKey = "slip_sigma";
  static constexpr const char* kSenseKey = "sense_sigma";
  // Wheel slip: each of a step robot's two wheels (separation 2r) travels (1 + σ·N(0,1))
  // times its commanded distance, independently for the turn and for the step.
  double slip_sigma = 0.0;
  // Perception: N(0, σ²) added to each coordinate of every measured position.
  double sense_sigma = 0.0;

  static NoiseModel from(const Params& team_params);
  bool slip() const { return slip_sigma > 0.0; }
  bool sense() const { return sense_sigma > 0.0; }
};

// Catalog entries for the two keys, for team strategies that expose the noise model.
std::vector<ParamInfo> noise_param_schema();

struct SimulationParts {
  Physics* physics = nullptr;
  TeamStrategy* team = nullptr;
  EvaderStrategy* evader = nullptr;
  const MotionPlanner* planner = nullptr;
  bool capture_applies = true;      // hunting worlds end with capture
  bool needs_robot_visibility = false;  // fill RobotObs::sees_robots (costs ray casts)
};

class Simulation {
 public:
  // `spec` and the parts must outlive the simulation.
  Simulation(const WorldSpec& spec, uint64_t seed, SimulationParts parts);

  const SimState& state() const { return state_; }
  bool done() const { return state_.outcome != Outcome::Running; }
  // Records the initial state (step 0) and checks capture there.
  void start(Recorder* recorder);
  // One tick; no-op when done.
  void tick(Recorder* recorder);
  // start() then tick() until done; returns the outcome. With `cancel`, it is read once
  // before each tick and the loop stops when it is set (a batch abandoning its episodes on a
  // second Ctrl-C): the outcome is then Running and the episode unfinished.
  Outcome run(Recorder* recorder, const std::atomic<bool>* cancel = nullptr);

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
  const Motion& commanded_motion(int agent_index) const { return commanded_[agent_index]; }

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

  const WorldSpec& spec_;
  SimulationParts parts_;
  SimState state_;
  std::unordered_map<int, int> robot_index_;  // robot id -> index in spec.robots
  TeamView team_view_;                // the view handed to a global team, reused per tick
  std::vector<SectorScan> scans_;     // this tick's readings, per agent
  std::vector<std::vector<int>> visible_;  // this tick's sight, per agent: agent indices
  std::vector<bool> sees_evader_;     // per robot
  std::vector<Vec2> prev_position_;

  NoiseModel noise_;
  std::vector<Rng> noise_rng_;       // per robot: Rng(seed, kNoiseStreamBase + id)
  std::vector<Pose> belief_;         // per robot: dead-reckoned pose (used when slip > 0)
  std::vector<Motion> commanded_;    // per agent: the last commanded turn and step
  // This tick's measurement noise in Σ_i, [robot i][k] for the k-th agent in visible_[i]
  // (filled when sense > 0).
  std::vector<std::vector<Vec2>> sense_noise_;
};

}  // namespace hunt
