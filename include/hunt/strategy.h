// The small interfaces the simulation loop runs over. Implementations live in
// strategies/ (decisions) and physics/ (the world); apps/ wires them together.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hunt/decision.h"
#include "hunt/observation.h"
#include "hunt/rng.h"

namespace hunt {

// Facts a strategy adds to summary.json as one named block (ddr: "ddr").
struct SummaryValue {
  std::string key;
  double value = 0.0;
  bool integer = false;  // write as an integer
  bool null = false;     // write null (not applicable / never happened)
};
struct SummaryBlock {
  std::string name;
  std::vector<SummaryValue> values;
  // The value named `key`, or null when the block has none.
  const SummaryValue* find(const std::string& key) const {
    for (const auto& v : values)
      if (v.key == key) return &v;
    return nullptr;
  }
};

// Per-agent random streams, keyed by robot id (see include/hunt/rng.h).
class RngStreams {
 public:
  virtual ~RngStreams() = default;
  virtual Rng& robot(int id) = 0;
};

// What every hunting team is, whatever it perceives: what the loop asks it once when the
// episode is built and what it reads after the episode ends. A team is either a
// TeamStrategy (one decision for all robots from the shared TeamView: the BCSLA family,
// greedy, DDR) or a LocalTeam (one RobotController per robot, each seeing only its own
// LocalView: LILCS). The loop refuses any other Team.
class Team {
 public:
  virtual ~Team() = default;
  // True when the strategy reads RobotObs::sees_robots (it costs a ray cast per pair in
  // range, so the loop fills it only on request).
  virtual bool needs_robot_visibility() const { return false; }
  // Whether the episode can end in capture: the loop tests the evader's capture condition
  // only for a team that hunts. The DDR paper's robot drives a distance to a goal instead.
  virtual bool capture_applies() const { return true; }
  // Extra trace.csv columns this strategy fills (AgentDecision::extra, in order).
  virtual std::vector<std::string> extra_columns() const { return {}; }
  // Read after the episode ends.
  virtual std::optional<SummaryBlock> summary_block() const { return std::nullopt; }
  // The outcome when max_steps is reached while running. A strategy whose goal is to hold a
  // state (the DDR paper: L inside the band) may turn the timeout into its success.
  virtual Outcome on_timeout() const { return Outcome::Timeout; }
  // An independent copy with the same memory, so a snapshot of the episode can carry on
  // from this point (Episode::snapshot()). A strategy that holds pointers into itself must
  // copy what they point to. The default, null, says the strategy cannot be copied: a
  // snapshot of an episode it runs is then refused.
  virtual std::unique_ptr<Team> clone() const { return nullptr; }
};

// A team with a global frame and communication: called once per tick with the shared view.
class TeamStrategy : public Team {
 public:
  virtual TeamDecision decide(const TeamView& view, RngStreams& rng) = 0;
};

// One robot of a team without communication or global frame: it decides from its own
// LocalView (robot frame, no world coordinate) and its own random stream, and nothing else
// reaches it. The target of a Position or Direction command is in the robot's own frame.
class RobotController {
 public:
  virtual ~RobotController() = default;
  virtual AgentDecision decide(const LocalView& view, Rng& rng) = 0;
  // As Team::clone().
  virtual std::unique_ptr<RobotController> clone() const { return nullptr; }
};

// A team of independent RobotControllers, one per robot id, made by make_controller() before
// the robot's first decision. The loop calls controller(id).decide() once per normal robot
// per tick; controllers share nothing but the team's fixed parameters.
class LocalTeam : public Team {
 public:
  LocalTeam() = default;
  // Copies clone every controller (copyable() is false when one of them cannot be).
  LocalTeam(const LocalTeam& other);
  LocalTeam& operator=(const LocalTeam&) = delete;

  virtual std::unique_ptr<RobotController> make_controller(int robot_id) const = 0;
  RobotController& controller(int robot_id);
  // The controller of a robot that has decided at least once, or null.
  const RobotController* find_controller(int robot_id) const;
  // Every controller made so far, by ascending robot id.
  std::vector<std::pair<int, const RobotController*>> controllers() const;
  bool copyable() const { return copyable_; }

 private:
  std::vector<std::pair<int, std::unique_ptr<RobotController>>> controllers_;  // sorted by id
  bool copyable_ = true;
};

class EvaderStrategy {
 public:
  virtual ~EvaderStrategy() = default;
  virtual EvaderDecision decide(const EvaderView& view, Rng& rng) = 0;
  // The papers' capture condition: the safety-motion strategy finds no feasible
  // direction among all Q candidates (bcsla eq. 10). Strategies for which capture
  // does not apply (the DDR paper) return false.
  virtual bool captured(const EvaderView& view) const = 0;
  virtual std::vector<std::string> extra_columns() const { return {}; }
  // As Team::clone(): a copy with the same memory, or null when it cannot be copied.
  virtual std::unique_ptr<EvaderStrategy> clone() const { return nullptr; }
};

// Direction optimization (bcsla §4.6): turns an ideal position, given in the robot's
// own polar coordinates (rho_r, theta_r), into a feasible turn and step of length at most
// rho_a that keeps D_safe from every sector's detecting border.
class MotionPlanner {
 public:
  virtual ~MotionPlanner() = default;
  virtual Motion plan(const SectorScan& scan, double rho_r, double theta_r, double rho_a) const = 0;
  // As Team::clone() (a planner with no memory copies its parameters).
  virtual std::unique_ptr<MotionPlanner> clone() const { return nullptr; }
};

}  // namespace hunt
