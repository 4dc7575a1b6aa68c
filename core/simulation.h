// The simulation loop over small interfaces. Per tick:
//   scripted events → sense → decide (team and evader) → direction optimization →
//   actuate → physics step → record → check capture / timeout.
// Strategies see views (core/observation.h), never the physics engine.
#pragma once

#include <string>
#include <vector>

#include "core/physics.h"
#include "core/sim_state.h"
#include "core/strategy.h"
#include "core/world_spec.h"

namespace hunt {

// What one tick decided, for recorders and frame sinks. Pointers are valid during the
// record() call only. At step 0 (the initial state) there are no decisions.
struct TickRecord {
  const TeamDecision* team = nullptr;
  const EvaderDecision* evader = nullptr;
  std::vector<const AgentDecision*> robot;  // indexed like SimState::agents (robots); null if none
};

class Recorder {
 public:
  virtual ~Recorder() = default;
  virtual void record(const WorldSpec& spec, const SimState& state, const TickRecord& tick) = 0;
};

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
  // start() then tick() until done; returns the outcome.
  Outcome run(Recorder* recorder);

  // Views as the strategies receive them (exposed for tests).
  TeamView team_view() const;
  LocalView local_view(int robot_index) const;
  EvaderView evader_view() const;

 private:
  void apply_events();
  void sense();
  Motion plan_motion(int agent, const Command& cmd, bool local_frame) const;
  void actuate(int agent, const Command& cmd, bool local_frame);
  void check_capture();

  const WorldSpec& spec_;
  SimulationParts parts_;
  SimState state_;
  std::vector<SectorScan> scans_;     // this tick's readings, per agent
  std::vector<bool> sees_evader_;     // per robot
  std::vector<Vec2> prev_position_;
};

}  // namespace hunt
