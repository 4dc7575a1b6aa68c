// The `lilcs` team: one LilcsController per robot id, each an independent LilcsRobot that
// receives only its robot's LocalView and random stream. The team itself never decides and
// never sees a TeamView; nothing flows from one controller to another.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hunt/strategy.h"
#include "hunt/world_spec.h"
#include "strategies/lilcs/lilcs_params.h"
#include "strategies/lilcs/lilcs_robot.h"

namespace hunt::lilcs {

// One LILCS robot behind the loop's per-robot interface: it relabels the robot's answer for
// the trace (state name, the extra columns).
class LilcsController final : public RobotController {
 public:
  explicit LilcsController(const LilcsParams& p) : robot_(p) {}
  AgentDecision decide(const LocalView& view, Rng& rng) override;
  std::unique_ptr<RobotController> clone() const override {
    return std::make_unique<LilcsController>(*this);
  }
  const LilcsRobot& robot() const { return robot_; }

 private:
  LilcsRobot robot_;
};

class LilcsTeam final : public LocalTeam {
 public:
  explicit LilcsTeam(const Params& params) : p_(LilcsParams::from(params)) {}

  std::unique_ptr<RobotController> make_controller(int robot_id) const override;
  // trace.csv: m_state (1..4), N_Γi, n_Πi, d_ce (−1 when unseen), partner id (0: none).
  std::vector<std::string> extra_columns() const override;
  // summary.json "lilcs": prediction entries / recoveries / expiries and catch judgements,
  // summed over the robots.
  std::optional<SummaryBlock> summary_block() const override;
  std::unique_ptr<Team> clone() const override {
    auto copy = std::make_unique<LilcsTeam>(*this);
    return copy->copyable() ? std::move(copy) : nullptr;
  }

  const LilcsParams& params() const { return p_; }
  // The robot object of an id, or null before its first decision.
  const LilcsRobot* robot(int id) const;

 private:
  LilcsParams p_;
};

}  // namespace hunt::lilcs
