// The small interfaces the simulation loop runs over. Implementations live in
// strategies/ (decisions) and physics/ (the world); apps/ wires them together.
#pragma once

#include <memory>
#include <optional>
#include <string>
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

// A hunting team. Global-frame strategies (BCSLA family, greedy, DDR) take the shared
// TeamView; local strategies (LILCS) take one LocalView per robot, in that robot's frame.
class TeamStrategy {
 public:
  enum class ViewKind { Team, Local };
  virtual ~TeamStrategy() = default;
  virtual ViewKind view_kind() const { return ViewKind::Team; }
  // True when the strategy reads RobotObs::sees_robots (it costs a ray cast per pair in
  // range, so the loop fills it only on request).
  virtual bool needs_robot_visibility() const { return false; }
  // Whether the episode can end in capture: the loop tests the evader's capture condition
  // only for a team that hunts. The DDR paper's robot drives a distance to a goal instead.
  virtual bool capture_applies() const { return true; }
  // ViewKind::Team: called once per tick.
  virtual TeamDecision decide(const TeamView& view, RngStreams& rng) {
    (void)view;
    (void)rng;
    return {};
  }
  // ViewKind::Local: called once per normal robot per tick. The target of a Position or
  // Direction command is in the robot's own frame.
  virtual AgentDecision decide_local(const LocalView& view, Rng& rng) {
    (void)view;
    (void)rng;
    return {};
  }
  // Extra trace.csv columns this strategy fills (AgentDecision::extra, in order).
  virtual std::vector<std::string> extra_columns() const { return {}; }
  // Read after the episode ends.
  virtual std::optional<SummaryBlock> summary_block() const { return std::nullopt; }
  // The outcome when max_steps is reached while running. A strategy whose goal is to hold a
  // state (ddr: L inside the band) may turn the timeout into its success.
  virtual Outcome on_timeout() const { return Outcome::Timeout; }
  // An independent copy with the same memory, so a snapshot of the episode can carry on
  // from this point (Episode::snapshot()). A strategy that holds pointers into itself must
  // copy what they point to. The default, null, says the strategy cannot be copied: a
  // snapshot of an episode it runs is then refused.
  virtual std::unique_ptr<TeamStrategy> clone() const { return nullptr; }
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
  // As TeamStrategy::clone(): a copy with the same memory, or null when it cannot be copied.
  virtual std::unique_ptr<EvaderStrategy> clone() const { return nullptr; }
};

// Direction optimization (bcsla §4.6): turns an ideal position, given in the robot's
// own polar coordinates (rho_r, theta_r), into a feasible turn and step of length at most
// rho_a that keeps D_safe from every sector's detecting border.
class MotionPlanner {
 public:
  virtual ~MotionPlanner() = default;
  virtual Motion plan(const SectorScan& scan, double rho_r, double theta_r, double rho_a) const = 0;
  // As TeamStrategy::clone() (a planner with no memory copies its parameters).
  virtual std::unique_ptr<MotionPlanner> clone() const { return nullptr; }
};

}  // namespace hunt
